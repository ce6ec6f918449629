// The law types users bring: `fmu` (an FMI 2.0 co-simulation FMU) and `plugin` (the C plug-in ABI),
// control/external_law.h.

#include "law_types.h"
#include "seaway/control/external_law.h"

namespace seaway::casefile {
namespace {

// A law users bring: fmu {file, step, inputs, outputs, parameters, isolate} or plugin
// {library, ...}.
void parseExternal(const YamlReader& r, bool fmu, const Case& c, ControllerSpec& s) {
  s.type = fmu ? "fmu" : "plugin";
  auto x = std::make_shared<ExternalLawSettings>();
  x->file = resolvePath(c.folder, r[fmu ? "file" : "library"].text());
  s.samplePeriod = r["step"].positive(Quantity::kTime);
  if (r.has("isolate"))
    x->isolate = r["isolate"].boolean();
  if (auto in = r.optional("inputs")) {
    in->requireMap();
    for (const std::string& var : in->keys())
      x->inputMap.emplace_back(var, (*in)[var].text());
  }
  const YamlReader out = r["outputs"];
  out.requireMap();
  for (const std::string& var : out.keys())
    s.outputMap.emplace_back(var, parseOutputs(out[var]));
  if (s.outputMap.empty())
    throw out.error("map at least one output to a command ({variable: fin.angle})");
  if (auto p = r.optional("parameters")) {
    p->requireMap();
    for (const std::string& name : p->keys()) {
      const YamlReader v = (*p)[name];
      const std::string t = v.text();
      const double value = t == "true" ? 1.0 : (t == "false" ? 0.0 : gainValue(v));
      x->parameters.emplace_back(name, value);
    }
  }
  s.settings = x;
}

// The keys of a law users bring (fmu: `file`, plugin: `library`).
std::vector<ComponentKey> externalKeys(const char* fileKey, const char* what) {
  return {{fileKey, std::nullopt, what, "required"},
          {"step", Quantity::kTime,
           "its communication step: evaluated at 0 and every step (a multiple of dt), held in "
           "between",
           "required"},
          {"inputs", std::nullopt, "map of its input variables to signals", "none"},
          {"outputs", std::nullopt, "map of its output variables to a command or a list of them",
           "required"},
          {"parameters", std::nullopt, "map of parameters set before initialisation (SI)", "none"},
          {"isolate", std::nullopt, "true: run it in a child process", "false"}};
}

// A law users bring: an FMU (`file`) or a plug-in (`library`).
ControllerType externalType(bool fmu) {
  return {
      fmu ? "fmu" : "plugin",
      externalKeys(fmu ? "file" : "library",
                   fmu ? "the FMI 2.0 co-simulation FMU, against the case folder"
                       : "the shared library, against the case folder"),
      [fmu](const YamlReader& r, const Case& c, ControllerSpec& s) { parseExternal(r, fmu, c, s); },
      [fmu](const ControllerSpec& s, double, const std::string& casePath) {
        return control::makeExternalLaw(s, fmu, casePath);
      },
      false,
      {},  // no entry offered: it needs its file
      {}};
}

}  // namespace

const ControllerType& fmuType() {
  static const ControllerType t = externalType(true);
  return t;
}

const ControllerType& pluginType() {
  static const ControllerType t = externalType(false);
  return t;
}

}  // namespace seaway::casefile
