#include "seaway/control/external_law.h"

#include <dlfcn.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "seaway/control/fmi2.h"
#include "seaway/error.h"
#include "seaway/plugin.h"

namespace seaway::control {
namespace fs = std::filesystem;

const char* causalityName(FmuVariable::Causality c) {
  switch (c) {
    case FmuVariable::Causality::kParameter:
      return "parameter";
    case FmuVariable::Causality::kCalculatedParameter:
      return "calculatedParameter";
    case FmuVariable::Causality::kInput:
      return "input";
    case FmuVariable::Causality::kOutput:
      return "output";
    case FmuVariable::Causality::kLocal:
      return "local";
    case FmuVariable::Causality::kIndependent:
      return "independent";
  }
  return "?";
}

const FmuVariable* FmuDescription::find(const std::string& name) const {
  for (const FmuVariable& v : variables)
    if (v.name == name)
      return &v;
  return nullptr;
}

namespace {

// ---- model description ----

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!v)
    return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

bool named(xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE &&
         std::strcmp(reinterpret_cast<const char*>(node->name), name) == 0;
}

}  // namespace

FmuDescription readModelDescription(const std::string& xml, const std::string& where) {
  const std::string file = where + "/modelDescription.xml";
  if (xml.size() > (64u << 20))
    throw InputError("the model description is larger than 64 MB", file);
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc(
      xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "modelDescription.xml", nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      xmlFreeDoc);
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    throw InputError(std::string("not well-formed XML: ") + (e && e->message ? e->message : "?"),
                     file, e ? e->line : 0);
  }
  // An FMI model description has no use for a DTD; refusing one keeps entity expansion (the
  // "billion laughs") out of the attribute reads below.
  if (doc->intSubset || doc->extSubset)
    throw InputError("a model description with a DOCTYPE is not taken", file);
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || !named(root, "fmiModelDescription"))
    throw InputError("no fmiModelDescription element", file);
  FmuDescription d;
  d.fmiVersion = attribute(root, "fmiVersion");
  if (d.fmiVersion != "2.0") {
    const std::string v = d.fmiVersion.empty() ? "none given" : d.fmiVersion;
    throw InputError("FMI version " + v + ": Seaway imports FMI 2.0 co-simulation FMUs only", file,
                     static_cast<int>(xmlGetLineNo(root)));
  }
  d.modelName = attribute(root, "modelName");
  d.guid = attribute(root, "guid");
  for (xmlNode* n = root->children; n; n = n->next) {
    if (named(n, "ModelExchange"))
      d.modelExchange = true;
    if (named(n, "CoSimulation")) {
      d.coSimulation = true;
      d.modelIdentifier = attribute(n, "modelIdentifier");
    }
    if (!named(n, "ModelVariables"))
      continue;
    for (xmlNode* v = n->children; v; v = v->next) {
      if (!named(v, "ScalarVariable"))
        continue;
      FmuVariable var;
      var.name = attribute(v, "name");
      var.line = static_cast<int>(xmlGetLineNo(v));
      const std::string vr = attribute(v, "valueReference");
      char* end = nullptr;
      const unsigned long r = std::strtoul(vr.c_str(), &end, 10);
      if (var.name.empty() || vr.empty() || *end != '\0' || r > 0xffffffffUL)
        throw InputError("a ScalarVariable needs a name and a valueReference", file, var.line);
      var.valueReference = static_cast<unsigned>(r);
      const std::string c = attribute(v, "causality");
      using C = FmuVariable::Causality;
      var.causality = c == "parameter"             ? C::kParameter
                      : c == "calculatedParameter" ? C::kCalculatedParameter
                      : c == "input"               ? C::kInput
                      : c == "output"              ? C::kOutput
                      : c == "independent"         ? C::kIndependent
                                                   : C::kLocal;
      for (xmlNode* t = v->children; t; t = t->next) {
        using T = FmuVariable::Type;
        if (t->type != XML_ELEMENT_NODE)
          continue;
        if (named(t, "Real"))
          var.type = T::kReal;
        else if (named(t, "Integer"))
          var.type = T::kInteger;
        else if (named(t, "Boolean"))
          var.type = T::kBoolean;
        else if (named(t, "String"))
          var.type = T::kString;
        else if (named(t, "Enumeration"))
          var.type = T::kEnumeration;
        else
          continue;
        var.unit = attribute(t, "unit");
      }
      d.variables.push_back(var);
    }
  }
  if (!d.coSimulation) {
    throw InputError(d.modelExchange ? "a model-exchange FMU: Seaway needs one exported for "
                                       "co-simulation (its solver inside)"
                                     : "the model description declares no co-simulation",
                     file, static_cast<int>(xmlGetLineNo(root)));
  }
  if (d.modelIdentifier.empty())
    throw InputError("the CoSimulation element names no modelIdentifier", file);
  return d;
}

namespace {

// ---- the unzipped FMU ----

class TempFolder {
 public:
  TempFolder() {
    static std::atomic<int> counter{0};
    m_path = fs::temp_directory_path() /
             ("seaway_fmu_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(m_path);
    fs::create_directories(m_path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return m_path; }

 private:
  fs::path m_path;
};

using ZipArchive = std::unique_ptr<zip_t, int (*)(zip_t*)>;

// The FMU opened as a zip archive; InputError (with libzip's reason) when it is none.
ZipArchive openFmu(const std::string& fmu) {
  int err = 0;
  zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &err);
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw InputError("not a readable FMU (a zip archive): " + why, fmu);
  }
  return ZipArchive(z, zip_close);
}

// The bytes of entry `index` of `size` bytes (from its stat); false when it cannot be read
// whole (a damaged archive).
bool readEntry(zip_t* z, zip_uint64_t index, std::uint64_t size, std::string& bytes) {
  zip_file_t* f = zip_fopen_index(z, index, 0);
  if (!f)
    return false;
  bytes.assign(static_cast<std::size_t>(size), '\0');
  const zip_int64_t got = bytes.empty() ? 0 : zip_fread(f, bytes.data(), bytes.size());
  zip_fclose(f);
  return got >= 0 && static_cast<std::uint64_t>(got) == size;
}

// Extracts every entry of the zip into `into` (names that climb out of it refused); returns
// the text of modelDescription.xml.
std::string unzip(const std::string& fmu, const fs::path& into) {
  const ZipArchive archive = openFmu(fmu);
  zip_t* z = archive.get();
  std::string description;
  bool haveDescription = false;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  std::uint64_t total = 0;
  for (zip_int64_t i = 0; i < n; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    const char* rawName = zip_get_name(z, index, 0);
    if (!rawName)
      continue;
    const std::string name = rawName;
    const fs::path rel = fs::path(name).lexically_normal();
    if (rel.is_absolute() || name.find("..") != std::string::npos)
      throw InputError("the FMU holds an entry outside its folder: " + name, fmu);
    if (!name.empty() && name.back() == '/') {
      fs::create_directories(into / rel);
      continue;
    }
    zip_stat_t st;
    if (zip_stat_index(z, index, 0, &st) != 0)
      throw InputError("a damaged entry in the FMU: " + name, fmu);
    total += st.size;
    if (total > (std::uint64_t(2) << 30))
      throw InputError("the FMU unpacks to more than 2 GB", fmu);
    std::string bytes;
    if (!readEntry(z, index, st.size, bytes))
      throw InputError("a damaged entry in the FMU: " + name, fmu);
    fs::create_directories((into / rel).parent_path());
    std::ofstream out(into / rel, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out)
      throw InputError("cannot unpack the FMU into " + into.string() + " (disk full?)", fmu);
    if (rel == "modelDescription.xml") {
      description = std::move(bytes);
      haveDescription = true;
    }
  }
  if (!haveDescription)
    throw InputError("no modelDescription.xml in the FMU", fmu);
  return description;
}

}  // namespace

FmuDescription describeFmu(const std::string& fmuPath) {
  const ZipArchive archive = openFmu(fmuPath);
  zip_t* z = archive.get();
  const zip_int64_t index = zip_name_locate(z, "modelDescription.xml", 0);
  zip_stat_t st;
  if (index < 0 || zip_stat_index(z, static_cast<zip_uint64_t>(index), 0, &st) != 0 ||
      st.size > (64u << 20))
    throw InputError("no modelDescription.xml in the FMU", fmuPath);
  std::string xml;
  if (!readEntry(z, static_cast<zip_uint64_t>(index), st.size, xml))
    throw InputError("a damaged modelDescription.xml in the FMU", fmuPath);
  return readModelDescription(xml, fmuPath);
}

namespace {

// ---- an FMU in this process ----

void fmuLogger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status,
               fmi2String category, fmi2String message, ...) {
  char text[1024];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message ? message : "", args);
  va_end(args);
  static const char* kStatus[] = {"ok", "warning", "discard", "error", "fatal", "pending"};
  const int s = static_cast<int>(status);
  std::cerr << "fmu " << (instance ? instance : "?") << " [" << (category ? category : "")
            << (s >= 0 && s < 6 ? std::string(category && *category ? ", " : "") + kStatus[s]
                                : std::string())
            << "]: " << text << "\n";
}

const char* statusName(fmi2Status s) {
  switch (s) {
    case fmi2OK:
      return "fmi2OK";
    case fmi2Warning:
      return "fmi2Warning";
    case fmi2Discard:
      return "fmi2Discard";
    case fmi2Error:
      return "fmi2Error";
    case fmi2Fatal:
      return "fmi2Fatal";
    case fmi2Pending:
      return "fmi2Pending";
  }
  return "?";
}

struct FmuSetup {
  std::string label;  // the law's name
  std::string fmu;    // the .fmu, for messages
  fs::path folder;    // unzipped
  FmuDescription description;
  std::vector<const FmuVariable*> inputs, outputs;
  std::vector<std::pair<const FmuVariable*, double>> parameters;
};

class FmuStepper : public ExternalStepper {
 public:
  explicit FmuStepper(const FmuSetup& s) : m_label(s.label) {
    const fs::path binaries = s.folder / "binaries";
    const fs::path lib = binaries / "linux64" / (s.description.modelIdentifier + ".so");
    if (!fs::exists(lib)) {
      std::string has;
      std::error_code ec;
      if (fs::is_directory(binaries, ec))
        for (const auto& e : fs::directory_iterator(binaries, ec))
          has += (has.empty() ? "" : ", ") + e.path().filename().string();
      throw InputError("no linux64 binary in the FMU (binaries/linux64/" +
                           s.description.modelIdentifier +
                           ".so; it has: " + (has.empty() ? "no binaries" : has) + ")",
                       s.fmu);
    }
    m_lib = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!m_lib)
      throw InputError(std::string("the FMU's binary does not load: ") + ::dlerror(), s.fmu);
    const auto resolve = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(m_lib, name));
      if (!fn)
        throw InputError(std::string("the FMU's binary lacks ") + name, s.fmu);
    };
    resolve(m_instantiate, "fmi2Instantiate");
    resolve(m_free, "fmi2FreeInstance");
    resolve(m_setup, "fmi2SetupExperiment");
    resolve(m_enter, "fmi2EnterInitializationMode");
    resolve(m_exit, "fmi2ExitInitializationMode");
    resolve(m_terminate, "fmi2Terminate");
    resolve(m_getReal, "fmi2GetReal");
    resolve(m_getInteger, "fmi2GetInteger");
    resolve(m_getBoolean, "fmi2GetBoolean");
    resolve(m_setReal, "fmi2SetReal");
    resolve(m_setInteger, "fmi2SetInteger");
    resolve(m_setBoolean, "fmi2SetBoolean");
    resolve(m_doStep, "fmi2DoStep");
    const std::string resources = "file://" + (s.folder / "resources").string();
    m_c = m_instantiate(s.label.c_str(), fmi2CoSimulation, s.description.guid.c_str(),
                        resources.c_str(), &m_callbacks, fmi2False, fmi2False);
    if (!m_c)
      throw InputError("fmi2Instantiate failed (see the FMU's log above)", s.fmu);
    const auto check = [&](fmi2Status st, const char* call) {
      if (st > fmi2Warning)
        throw InputError(std::string(call) + " returned " + statusName(st), s.fmu);
    };
    check(m_setup(m_c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    for (const auto& [v, value] : s.parameters)
      check(set(*v, value), ("setting parameter " + v->name).c_str());
    check(m_enter(m_c), "fmi2EnterInitializationMode");
    check(m_exit(m_c), "fmi2ExitInitializationMode");
    m_initialised = true;
    for (const FmuVariable* v : s.inputs)
      m_inputs.push_back(*v);
    for (const FmuVariable* v : s.outputs)
      m_outputs.push_back(*v);
    for (const FmuVariable& v : m_inputs)
      if (v.type == FmuVariable::Type::kReal)
        m_realIn.push_back(v.valueReference);
    m_realInValues.resize(m_realIn.size());
  }
  ~FmuStepper() override {
    if (m_c) {
      if (m_initialised && !m_fatal)
        m_terminate(m_c);
      if (!m_fatal)
        m_free(m_c);
    }
    if (m_lib)
      ::dlclose(m_lib);
  }
  FmuStepper(const FmuStepper&) = delete;
  FmuStepper& operator=(const FmuStepper&) = delete;

  void step(double t, double h, const double* in, double* out) override {
    // Real inputs in one call; integer and boolean ones one by one.
    std::size_t r = 0;
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
      if (m_inputs[i].type == FmuVariable::Type::kReal)
        m_realInValues[r++] = in[i];
      else
        fail(set(m_inputs[i], in[i]), "setting " + m_inputs[i].name, t);
    }
    if (!m_realIn.empty())
      fail(m_setReal(m_c, m_realIn.data(), m_realIn.size(), m_realInValues.data()), "fmi2SetReal",
           t);
    fail(m_doStep(m_c, t, h, fmi2True), "fmi2DoStep", t);
    for (std::size_t k = 0; k < m_outputs.size(); ++k)
      out[k] = get(m_outputs[k], t);
  }

 private:
  fmi2Status set(const FmuVariable& v, double value) {
    const fmi2ValueReference vr = v.valueReference;
    switch (v.type) {
      case FmuVariable::Type::kReal:
        return m_setReal(m_c, &vr, 1, &value);
      case FmuVariable::Type::kBoolean: {
        const fmi2Boolean b = value != 0.0 ? fmi2True : fmi2False;
        return m_setBoolean(m_c, &vr, 1, &b);
      }
      default: {
        const fmi2Integer i = static_cast<fmi2Integer>(std::lround(value));
        return m_setInteger(m_c, &vr, 1, &i);
      }
    }
  }
  double get(const FmuVariable& v, double t) {
    const fmi2ValueReference vr = v.valueReference;
    switch (v.type) {
      case FmuVariable::Type::kReal: {
        fmi2Real x = 0.0;
        fail(m_getReal(m_c, &vr, 1, &x), "fmi2GetReal", t);
        return x;
      }
      case FmuVariable::Type::kBoolean: {
        fmi2Boolean b = fmi2False;
        fail(m_getBoolean(m_c, &vr, 1, &b), "fmi2GetBoolean", t);
        return b ? 1.0 : 0.0;
      }
      default: {
        fmi2Integer i = 0;
        fail(m_getInteger(m_c, &vr, 1, &i), "fmi2GetInteger", t);
        return static_cast<double>(i);
      }
    }
  }
  void fail(fmi2Status st, const std::string& call, double t) {
    if (st <= fmi2Warning)
      return;
    if (st == fmi2Fatal)
      m_fatal = true;
    std::ostringstream msg;
    msg << "FMU '" << m_label << "': " << call << " returned " << statusName(st) << " at t = " << t
        << " s";
    throw ModelFailure(msg.str());
  }

  std::string m_label;
  void* m_lib = nullptr;
  fmi2Component m_c = nullptr;
  bool m_initialised = false, m_fatal = false;
  const fmi2CallbackFunctions m_callbacks{fmuLogger, std::calloc, std::free, nullptr, nullptr};
  fmi2InstantiateTYPE* m_instantiate = nullptr;
  fmi2FreeInstanceTYPE* m_free = nullptr;
  fmi2SetupExperimentTYPE* m_setup = nullptr;
  fmi2EnterInitializationModeTYPE* m_enter = nullptr;
  fmi2ExitInitializationModeTYPE* m_exit = nullptr;
  fmi2TerminateTYPE* m_terminate = nullptr;
  fmi2GetRealTYPE* m_getReal = nullptr;
  fmi2GetIntegerTYPE* m_getInteger = nullptr;
  fmi2GetBooleanTYPE* m_getBoolean = nullptr;
  fmi2SetRealTYPE* m_setReal = nullptr;
  fmi2SetIntegerTYPE* m_setInteger = nullptr;
  fmi2SetBooleanTYPE* m_setBoolean = nullptr;
  fmi2DoStepTYPE* m_doStep = nullptr;
  std::vector<FmuVariable> m_inputs, m_outputs;
  std::vector<fmi2ValueReference> m_realIn;
  std::vector<fmi2Real> m_realInValues;
};

// ---- a plug-in ----

class PluginStepper : public ExternalStepper {
 public:
  PluginStepper(const ControllerSpec& spec, const std::string& library) : m_label(spec.name) {
    const ExternalLawSettings& settings = spec.settingsAs<ExternalLawSettings>();
    m_lib = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!m_lib)
      throw InputError(std::string("the plug-in does not load: ") + ::dlerror());
    auto entry =
        reinterpret_cast<seaway_plugin_entry_function>(::dlsym(m_lib, "seaway_plugin_entry"));
    if (!entry)
      throw InputError("not a Seaway plug-in: " + library + " exports no seaway_plugin_entry");
    m_api = entry();
    if (!m_api)
      throw InputError("the plug-in's seaway_plugin_entry returned no table");
    if (m_api->abi_version != SEAWAY_PLUGIN_ABI_VERSION) {
      throw InputError("the plug-in was built for plug-in ABI version " +
                       std::to_string(m_api->abi_version) + "; this Seaway takes version " +
                       std::to_string(SEAWAY_PLUGIN_ABI_VERSION) +
                       " (rebuild it against this seaway/plugin.h)");
    }
    if (!m_api->create || !m_api->input_count || !m_api->input_name || !m_api->output_count ||
        !m_api->output_name || !m_api->step || !m_api->destroy)
      throw InputError("the plug-in's table leaves a function out");
    std::vector<const char*> names;
    std::vector<double> values;
    for (const auto& [n, v] : settings.parameters) {
      names.push_back(n.c_str());
      values.push_back(v);
    }
    char error[512] = {0};
    m_self = m_api->create(names.data(), values.data(), static_cast<int>(names.size()), error,
                           static_cast<int>(sizeof error));
    if (!m_self)
      throw InputError(std::string("the plug-in refused its parameters: ") +
                       (error[0] ? error : "no reason given"));
    const auto list = [&](int count, const char* (*nameOf)(void*, int)) {
      std::vector<std::string> out;
      for (int i = 0; i < count; ++i) {
        const char* s = nameOf(m_self, i);
        out.emplace_back(s ? s : "");
      }
      return out;
    };
    const std::vector<std::string> ins = list(m_api->input_count(m_self), m_api->input_name);
    const std::vector<std::string> outs = list(m_api->output_count(m_self), m_api->output_name);
    const auto joined = [](const std::vector<std::string>& v) {
      std::string s;
      for (const std::string& x : v)
        s += (s.empty() ? "" : ", ") + x;
      return s.empty() ? std::string("none") : s;
    };
    for (const auto& [var, signal] : settings.inputMap) {
      const auto it = std::find(ins.begin(), ins.end(), var);
      if (it == ins.end())
        throw InputError("the plug-in has no input '" + var + "' (inputs: " + joined(ins) + ")");
      m_inIndex.push_back(static_cast<int>(it - ins.begin()));
    }
    for (const auto& [var, commands] : spec.outputMap) {
      const auto it = std::find(outs.begin(), outs.end(), var);
      if (it == outs.end()) {
        const bool isInput = std::find(ins.begin(), ins.end(), var) != ins.end();
        throw InputError("the plug-in has no output '" + var + "'" +
                         (isInput ? " (it is an input)" : "") + " (outputs: " + joined(outs) + ")");
      }
      m_outIndex.push_back(static_cast<int>(it - outs.begin()));
    }
    m_in.assign(ins.size(), 0.0);
    m_out.assign(outs.size(), 0.0);
  }
  ~PluginStepper() override {
    if (m_self)
      m_api->destroy(m_self);
    if (m_lib)
      ::dlclose(m_lib);
  }
  PluginStepper(const PluginStepper&) = delete;
  PluginStepper& operator=(const PluginStepper&) = delete;

  void step(double t, double h, const double* in, double* out) override {
    for (std::size_t i = 0; i < m_inIndex.size(); ++i)
      m_in[static_cast<std::size_t>(m_inIndex[i])] = in[i];
    char error[512] = {0};
    if (m_api->step(m_self, t, h, m_in.data(), m_out.data(), error,
                    static_cast<int>(sizeof error)) != 0) {
      std::ostringstream msg;
      msg << "plug-in '" << m_label << "': its step failed at t = " << t
          << " s: " << (error[0] ? error : "no reason given");
      throw ModelFailure(msg.str());
    }
    for (std::size_t k = 0; k < m_outIndex.size(); ++k)
      out[k] = m_out[static_cast<std::size_t>(m_outIndex[k])];
  }

 private:
  std::string m_label;
  void* m_lib = nullptr;
  const seaway_plugin_api* m_api = nullptr;
  void* m_self = nullptr;
  std::vector<int> m_inIndex, m_outIndex;
  std::vector<double> m_in, m_out;
};

// ---- a stepper in a child process ----

bool writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0)
      return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::recv(fd, p, n, 0);
    if (r < 0 && errno == EINTR)
      continue;
    if (r <= 0)
      return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

// Message to the parent: a status (0 ok, 1 input error, 2 model failure) and text or values.
bool sendStatus(int fd, int status, const std::string& text) {
  const std::int32_t s = status;
  const std::uint32_t n = static_cast<std::uint32_t>(text.size());
  return writeAll(fd, &s, sizeof s) && writeAll(fd, &n, sizeof n) &&
         writeAll(fd, text.data(), text.size());
}

class ChildStepper : public ExternalStepper {
 public:
  ChildStepper(const std::string& label, std::size_t inputs, std::size_t outputs,
               const std::function<std::unique_ptr<ExternalStepper>()>& make)
      : m_label(label), m_in(inputs), m_out(outputs) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0)
      throw InputError("cannot open the socket to an isolated controller");
    std::cout.flush();
    std::cerr.flush();
    m_pid = ::fork();
    if (m_pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw InputError("cannot start the isolated controller's process");
    }
    if (m_pid == 0) {
      ::close(fds[0]);
      serve(fds[1], make);  // never returns
    }
    ::close(fds[1]);
    m_fd = fds[0];
    std::int32_t status = 0;
    std::uint32_t n = 0;
    if (!readAll(m_fd, &status, sizeof status) || !readAll(m_fd, &n, sizeof n))
      throw InputError("the isolated controller's process ended while loading: " + ended());
    std::string text(n, '\0');
    if (n > 0 && !readAll(m_fd, text.data(), n))
      throw InputError("the isolated controller's process ended while loading: " + ended());
    if (status != 0)
      throw InputError(text);
  }
  ~ChildStepper() override {
    if (m_fd >= 0)
      ::close(m_fd);  // the child sees the end and leaves
    if (m_pid > 0) {
      int st = 0;
      ::waitpid(m_pid, &st, 0);
    }
  }
  ChildStepper(const ChildStepper&) = delete;
  ChildStepper& operator=(const ChildStepper&) = delete;

  void step(double t, double h, const double* in, double* out) override {
    const double head[2] = {t, h};
    std::int32_t status = 0;
    const bool sent =
        writeAll(m_fd, head, sizeof head) && writeAll(m_fd, in, m_in * sizeof(double));
    if (!sent || !readAll(m_fd, &status, sizeof status))
      lost(t);
    if (status == 0) {
      if (!readAll(m_fd, out, m_out * sizeof(double)))
        lost(t);
      return;
    }
    std::uint32_t n = 0;
    if (!readAll(m_fd, &n, sizeof n))
      lost(t);
    std::string text(n, '\0');
    if (n > 0 && !readAll(m_fd, text.data(), n))
      lost(t);
    throw ModelFailure(text);
  }

 private:
  [[noreturn]] void serve(int fd, const std::function<std::unique_ptr<ExternalStepper>()>& make) {
    std::unique_ptr<ExternalStepper> stepper;
    try {
      stepper = make();
    } catch (const std::exception& e) {
      sendStatus(fd, 1, e.what());
      ::_exit(0);
    }
    if (!sendStatus(fd, 0, ""))
      ::_exit(0);
    std::vector<double> in(m_in), out(m_out);
    double head[2];
    while (readAll(fd, head, sizeof head) && readAll(fd, in.data(), m_in * sizeof(double))) {
      try {
        stepper->step(head[0], head[1], in.data(), out.data());
      } catch (const std::exception& e) {
        if (!sendStatus(fd, 2, e.what()))
          break;
        continue;
      }
      const std::int32_t ok = 0;
      if (!writeAll(fd, &ok, sizeof ok) || !writeAll(fd, out.data(), m_out * sizeof(double)))
        break;
    }
    stepper.reset();
    ::_exit(0);
  }
  // How the child ended (it is gone: the socket closed).
  std::string ended() {
    int st = 0;
    if (m_pid > 0 && ::waitpid(m_pid, &st, 0) == m_pid) {
      m_pid = -1;
      if (WIFSIGNALED(st)) {
        const int sig = WTERMSIG(st);
        return "killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
      }
      if (WIFEXITED(st))
        return "exited with status " + std::to_string(WEXITSTATUS(st));
    }
    return "gone";
  }
  [[noreturn]] void lost(double t) {
    std::ostringstream msg;
    msg << "controller '" << m_label << "': its isolated process ended in the step at t = " << t
        << " s: " << ended();
    throw ModelFailure(msg.str());
  }

  std::string m_label;
  std::size_t m_in, m_out;
  pid_t m_pid = -1;
  int m_fd = -1;
};

// ---- the law ----

class ExternalLaw : public Controller {
 public:
  ExternalLaw(const ControllerSpec& spec, bool fmu, std::string casePath)
      : Controller(spec.name),
        m_spec(spec),
        m_settings(spec.settingsAs<ExternalLawSettings>()),
        m_fmu(fmu),
        m_casePath(std::move(casePath)) {
    for (const auto& [var, signal] : m_settings.inputMap)
      m_signals.push_back(signal);
    for (const auto& [var, commands] : spec.outputMap)
      m_outputs.push_back(var);
  }
  std::vector<std::string> inputNames() const override { return m_signals; }
  int outputCount() const override { return static_cast<int>(m_outputs.size()); }
  std::vector<std::string> outputVariables() const override { return m_outputs; }
  double samplePeriod() const override { return m_spec.samplePeriod; }
  void setInputUnits(const std::vector<std::string>& units) override {
    checkUnits(units, m_fmuInputs, "input", m_signals);
  }
  void setOutputUnits(const std::vector<std::string>& units) override {
    checkUnits(units, m_fmuOutputs, "output", {});
  }
  // The outputs held from the last communication point (the run's); the binary's own state is
  // inside it (one instance per law: a model with an external law runs one run at a time).
  struct Held : system::ModelDataOf<Held> {
    std::vector<double> values;
    void save(std::vector<double>& out) const override {
      out.insert(out.end(), values.begin(), values.end());
    }
    void load(system::RunStateReader& in) override { in.next(values.data(), values.size()); }
  };
  std::unique_ptr<system::ModelData> makeData() const override {
    auto h = std::make_unique<Held>();
    h->values.assign(m_outputs.size(), 0.0);
    return h;
  }
  void compute(double /*t*/, const double* /*in*/, Eigen::Ref<const Eigen::VectorXd> /*z*/,
               const system::ModelData* data, double* out) const override {
    const std::vector<double>& held = static_cast<const Held*>(data)->values;
    for (std::size_t k = 0; k < held.size(); ++k)
      out[k] = held[k];
  }
  void sample(double t, const double* in, double dt, system::ModelData* data) const override {
    m_stepper->step(t, dt, in, static_cast<Held*>(data)->values.data());
  }
  std::string checkpointObstacle() const override {
    return kindName() + " '" + name() +
           "' keeps its state inside its binary, which checkpoints cannot save";
  }
  std::vector<std::string> columnNames() const override {
    std::vector<std::string> n;
    for (const std::string& v : m_outputs)
      n.push_back(name() + "_" + v);
    return n;
  }
  void columns(double /*t*/, const double* /*in*/, Eigen::Ref<const Eigen::VectorXd> /*z*/,
               const system::ModelData* data, std::vector<double>& values) const override {
    const std::vector<double>& held = static_cast<const Held*>(data)->values;
    values.insert(values.end(), held.begin(), held.end());
  }

  // Loading (called once by makeExternalLaw).
  void loadFmu(const std::string& file);
  void loadPlugin(const std::string& file);

 private:
  InputError error(const std::string& what) const {
    return InputError(kindName() + " '" + name() + "': " + what, m_casePath, m_spec.line,
                      m_spec.key);
  }
  std::string kindName() const { return m_fmu ? "FMU" : "plug-in"; }
  // The stepper `make` builds, in this process or (isolate) in a child that builds it.
  void start(const std::function<std::unique_ptr<ExternalStepper>()>& make);
  void checkUnits(const std::vector<std::string>& units,
                  const std::vector<const FmuVariable*>& vars, const char* what,
                  const std::vector<std::string>& signals) const {
    for (std::size_t i = 0; i < vars.size() && i < units.size(); ++i) {
      const std::string& declared = vars[i]->unit;
      if (declared.empty() || units[i].empty() || declared == units[i])
        continue;
      throw error(std::string("its ") + what + " '" + vars[i]->name + "' is declared in " +
                  declared + ", but " +
                  (i < signals.size() ? "the signal " + signals[i] : std::string("its command")) +
                  " is in " + units[i] + " (Seaway's signals and commands are SI, radians)");
    }
  }

  ControllerSpec m_spec;
  ExternalLawSettings m_settings;
  bool m_fmu = true;  // an FMU, else a plug-in
  std::string m_casePath;
  std::vector<std::string> m_signals, m_outputs;
  std::unique_ptr<TempFolder> m_folder;  // before the stepper: removed after it
  FmuDescription m_description;
  std::vector<const FmuVariable*> m_fmuInputs, m_fmuOutputs;
  std::unique_ptr<ExternalStepper> m_stepper;
};

void ExternalLaw::loadFmu(const std::string& file) {
  if (!fs::is_regular_file(file))
    throw error("no FMU file " + file);
  m_folder = std::make_unique<TempFolder>();
  std::string xml;
  try {
    xml = unzip(file, m_folder->path());
    m_description = readModelDescription(xml, file);
  } catch (const InputError& e) {
    throw error(e.what());
  }
  FmuSetup setup;
  setup.label = name();
  setup.fmu = file;
  setup.folder = m_folder->path();
  setup.description = m_description;
  const auto variable = [&](const std::string& var, FmuVariable::Causality want,
                            const char* role) -> const FmuVariable* {
    const FmuVariable* v = setup.description.find(var);
    if (!v)
      throw error("no variable '" + var + "' in its model description");
    if (v->causality != want)
      throw error("its variable '" + var + "' is " + causalityName(v->causality) + ", not " +
                  causalityName(want) + " (" + role + ")");
    if (v->type == FmuVariable::Type::kString || v->type == FmuVariable::Type::kEnumeration)
      throw error("its variable '" + var + "' is not a Real, Integer or Boolean");
    return v;
  };
  for (const auto& [var, signal] : m_settings.inputMap)
    setup.inputs.push_back(
        variable(var, FmuVariable::Causality::kInput, "it cannot take a signal"));
  for (const auto& [var, commands] : m_spec.outputMap)
    setup.outputs.push_back(
        variable(var, FmuVariable::Causality::kOutput, "it cannot drive a command"));
  for (const auto& [var, value] : m_settings.parameters)
    setup.parameters.emplace_back(
        variable(var, FmuVariable::Causality::kParameter, "it cannot be set from the case"), value);
  // Pointers into setup.description; keep the law's copies pointing into its own.
  for (const FmuVariable* v : setup.inputs)
    m_fmuInputs.push_back(m_description.find(v->name));
  for (const FmuVariable* v : setup.outputs)
    m_fmuOutputs.push_back(m_description.find(v->name));
  start([setup]() { return std::make_unique<FmuStepper>(setup); });
}

void ExternalLaw::loadPlugin(const std::string& file) {
  if (!fs::is_regular_file(file))
    throw error("no plug-in library " + file);
  const ControllerSpec spec = m_spec;
  start([spec, file]() { return std::make_unique<PluginStepper>(spec, file); });
}

void ExternalLaw::start(const std::function<std::unique_ptr<ExternalStepper>()>& make) {
  try {
    if (m_settings.isolate)
      m_stepper = std::make_unique<ChildStepper>(name(), m_settings.inputMap.size(),
                                                 m_spec.outputMap.size(), make);
    else
      m_stepper = make();
  } catch (const InputError& e) {
    throw error(e.what());
  }
}

}  // namespace

std::unique_ptr<Controller> makeExternalLaw(const ControllerSpec& spec, bool fmu,
                                            const std::string& casePath) {
  auto law = std::make_unique<ExternalLaw>(spec, fmu, casePath);
  const std::string& file = spec.settingsAs<ExternalLawSettings>().file;
  if (fmu)
    law->loadFmu(file);
  else
    law->loadPlugin(file);
  return law;
}

}  // namespace seaway::control
