/* A control-law plug-in of the tests (seaway/plugin.h): the PD roll law of the test FMU,
 * delta = -(kp roll + kd roll_rate), with parameters kp, kd (default 4 s) and fail_at (s: its
 * step fails from that time on). Built with SEAWAY_TEST_ABI it reports that ABI version (the
 * mismatch test). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "seaway/plugin.h"

#ifndef SEAWAY_TEST_ABI
#define SEAWAY_TEST_ABI SEAWAY_PLUGIN_ABI_VERSION
#endif

typedef struct {
  double kp, kd, failAt;
} PdLaw;

static void* create(const char* const* names, const double* values, int count, char* error,
                    int errorSize) {
  PdLaw* l = (PdLaw*)calloc(1, sizeof(PdLaw));
  if (!l)
    return NULL;
  l->kd = 4.0;
  l->failAt = -1.0;
  for (int i = 0; i < count; ++i) {
    if (strcmp(names[i], "kp") == 0) {
      l->kp = values[i];
    } else if (strcmp(names[i], "kd") == 0) {
      l->kd = values[i];
    } else if (strcmp(names[i], "fail_at") == 0) {
      l->failAt = values[i];
    } else {
      snprintf(error, (size_t)errorSize, "no parameter '%s' (kp, kd, fail_at)", names[i]);
      free(l);
      return NULL;
    }
  }
  return l;
}

static int inputCount(void* self) {
  (void)self;
  return 2;
}
static const char* inputName(void* self, int i) {
  (void)self;
  return i == 0 ? "roll" : "roll_rate";
}
static int outputCount(void* self) {
  (void)self;
  return 1;
}
static const char* outputName(void* self, int i) {
  (void)self;
  (void)i;
  return "delta";
}

static int step(void* self, double t, double dt, const double* in, double* out, char* error,
                int errorSize) {
  PdLaw* l = (PdLaw*)self;
  (void)dt;
  if (l->failAt >= 0.0 && t >= l->failAt) {
    snprintf(error, (size_t)errorSize, "asked to fail at t = %g s", t);
    return 1;
  }
  double y = 0.0;
  y += -l->kp * in[0];
  y += -l->kd * in[1];
  out[0] = y;
  return 0;
}

static void destroy(void* self) {
  free(self);
}

static const struct seaway_plugin_api kApi = {SEAWAY_TEST_ABI, "pd roll law", create,
                                              inputCount,      inputName,     outputCount,
                                              outputName,      step,          destroy};

const struct seaway_plugin_api* seaway_plugin_entry(void) {
  return &kApi;
}
