/* Seaway's C plug-in ABI for control laws (doc/case-file.md, `control`, type plugin).
 *
 * A plug-in is a shared library that exports one function,
 *     const struct seaway_plugin_api* seaway_plugin_entry(void);
 * returning a table whose abi_version is SEAWAY_PLUGIN_ABI_VERSION. Seaway calls create with
 * the case's named parameters, asks for the names of the inputs and outputs, then calls step
 * once per communication step (the case's `step`) with the inputs at that instant; the
 * outputs it writes are held until the next call. destroy ends the instance. Every call of
 * one instance comes from one thread. A function that fails writes a message of at most
 * error_size bytes (with its terminating zero) into error and returns non-zero (create:
 * null). C only: no exceptions may leave the library. */
#ifndef SEAWAY_PLUGIN_H
#define SEAWAY_PLUGIN_H

#ifdef __cplusplus
extern "C" {
#endif

#define SEAWAY_PLUGIN_ABI_VERSION 1

struct seaway_plugin_api {
  int abi_version; /* SEAWAY_PLUGIN_ABI_VERSION of the header the plug-in was built with */
  const char* name;
  /* A new instance; parameter names and values (SI) as the case gives them. */
  void* (*create)(const char* const* parameter_names, const double* parameter_values,
                  int parameter_count, char* error, int error_size);
  int (*input_count)(void* self);
  const char* (*input_name)(void* self, int index);
  int (*output_count)(void* self);
  const char* (*output_name)(void* self, int index);
  /* Advances from t to t + dt with the inputs at t; writes every output. */
  int (*step)(void* self, double t, double dt, const double* inputs, double* outputs, char* error,
              int error_size);
  void (*destroy)(void* self);
};

typedef const struct seaway_plugin_api* (*seaway_plugin_entry_function)(void);

#ifdef __cplusplus
}
#endif

#endif /* SEAWAY_PLUGIN_H */
