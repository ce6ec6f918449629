/* FMI 2.0 co-simulation FMUs of the tests, written in the project (tests/fmu/CMakeLists.txt
 * builds them and zips each with its modelDescription.xml into a .fmu):
 *   SEAWAY_FMU_PD: a PD roll law for fins, delta = -(kp roll + kd roll_rate), stateless;
 *   SEAWAY_FMU_PI: a PI law on the roll rate with anti-windup, delta = clamp(kp e + ki I,
 *     +-limit), e = -roll_rate, I += e h after each step unless the output is saturated and
 *     e drives it further (internal state: I).
 * Both compute their output in fmi2DoStep from the inputs set before it. Parameters fail_at,
 * discard_at and abort_at (s, negative: never) make fmi2DoStep return fmi2Error or
 * fmi2Discard, or call abort(), at the first step at or after that time: the tests' faults. */
#include <stdlib.h>
#include <string.h>

#include "seaway/control/fmi2.h"

#define VR_KP 0
#define VR_KD 1
#define VR_FAIL_AT 2
#define VR_ABORT_AT 3
#define VR_DISCARD_AT 4
#define VR_KI 5
#define VR_LIMIT 6
#define VR_STEPS 7 /* Integer output: the number of steps taken */
#define VR_ROLL 10
#define VR_ROLL_RATE 11
#define VR_DELTA 20

typedef struct {
  double kp, kd, ki, limit, failAt, abortAt, discardAt;
  double roll, rollRate, delta, integral;
  int steps;
  const fmi2CallbackFunctions* cb;
  char name[64];
} Law;

static double* realSlot(Law* l, fmi2ValueReference vr) {
  switch (vr) {
    case VR_KP:
      return &l->kp;
    case VR_KD:
      return &l->kd;
    case VR_KI:
      return &l->ki;
    case VR_LIMIT:
      return &l->limit;
    case VR_FAIL_AT:
      return &l->failAt;
    case VR_ABORT_AT:
      return &l->abortAt;
    case VR_DISCARD_AT:
      return &l->discardAt;
    case VR_ROLL:
      return &l->roll;
    case VR_ROLL_RATE:
      return &l->rollRate;
    case VR_DELTA:
      return &l->delta;
    default:
      return NULL;
  }
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                              fmi2String resources, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)guid;
  (void)resources;
  (void)visible;
  (void)loggingOn;
  if (fmuType != fmi2CoSimulation || !functions)
    return NULL;
  Law* l = (Law*)functions->allocateMemory(1, sizeof(Law));
  if (!l)
    return NULL;
  l->kd = 4.0;
  l->limit = 0.4;
  l->failAt = l->abortAt = l->discardAt = -1.0;
  l->cb = functions;
  strncpy(l->name, instanceName ? instanceName : "", sizeof l->name - 1);
  functions->logger(functions->componentEnvironment, l->name, fmi2OK, "log", "instantiated (%s)",
#ifdef SEAWAY_FMU_PI
                    "PI"
#else
                    "PD"
#endif
  );
  return l;
}

void fmi2FreeInstance(fmi2Component c) {
  Law* l = (Law*)c;
  if (l)
    l->cb->freeMemory(l);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  (void)c;
  (void)toleranceDefined;
  (void)tolerance;
  (void)startTime;
  (void)stopTimeDefined;
  (void)stopTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  (void)c;
  return fmi2OK;
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  (void)c;
  return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c) {
  (void)c;
  return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  Law* l = (Law*)c;
  for (size_t i = 0; i < nvr; ++i) {
    double* slot = realSlot(l, vr[i]);
    if (!slot || vr[i] == VR_DELTA)
      return fmi2Error;
    *slot = value[i];
  }
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  Law* l = (Law*)c;
  for (size_t i = 0; i < nvr; ++i) {
    double* slot = realSlot(l, vr[i]);
    if (!slot)
      return fmi2Error;
    value[i] = *slot;
  }
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  (void)c;
  (void)vr;
  (void)value;
  return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  Law* l = (Law*)c;
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != VR_STEPS)
      return fmi2Error;
    value[i] = l->steps;
  }
  return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  (void)c;
  (void)vr;
  (void)value;
  return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  (void)c;
  (void)vr;
  (void)value;
  return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
  Law* l = (Law*)c;
  (void)noSetPrior;
  if (l->abortAt >= 0.0 && t >= l->abortAt)
    abort();
  if (l->failAt >= 0.0 && t >= l->failAt) {
    l->cb->logger(l->cb->componentEnvironment, l->name, fmi2Error, "error",
                  "asked to fail at t = %g s", t);
    return fmi2Error;
  }
  if (l->discardAt >= 0.0 && t >= l->discardAt)
    return fmi2Discard;
#ifdef SEAWAY_FMU_PI
  const double e = -l->rollRate;
  const double raw = l->kp * e + l->ki * l->integral;
  l->delta = raw > l->limit ? l->limit : (raw < -l->limit ? -l->limit : raw);
  const int saturated = (raw > l->limit && e > 0.0) || (raw < -l->limit && e < 0.0);
  if (!saturated)
    l->integral += e * h;
#else
  (void)h;
  double y = 0.0;
  y += -l->kp * l->roll;
  y += -l->kd * l->rollRate;
  l->delta = y;
#endif
  ++l->steps;
  return fmi2OK;
}
