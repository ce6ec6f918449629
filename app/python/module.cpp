// seaway._seaway: the Python bindings of the core (pybind11). The Python package `seaway`
// (app/python/seaway/__init__.py) wraps these functions into Case, RunResult and xarray
// datasets; everything here takes and returns plain Python and NumPy values.
//
// Every long computation releases the GIL (runs, the panel method, RAOs, sweeps, assessments);
// a progress callback takes it back for the call. Seaway's InputError becomes
// seaway.InputError (a ValueError) with the attributes file, line, key and detail; its other
// errors seaway.Error (a RuntimeError).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/analysis/case_raos.h"
#include "seaway/analysis/load_raos.h"
#include "seaway/analysis/operability.h"
#include "seaway/analysis/sweep.h"
#include "seaway/analysis/sweep_manifest.h"
#include "seaway/atomic_file.h"
#include "seaway/build/hull_modes.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/wamit.h"
#include "seaway/parallel.h"
#include "seaway/version.h"
#include "seaway/waves/dispersion.h"

namespace py = pybind11;

namespace seaway::python {
namespace {

PyObject* g_error = nullptr;
PyObject* g_inputError = nullptr;

// A flag another Python thread sets to stop a run, a sweep or an assessment.
struct CancelToken {
  std::atomic<bool> flag{false};
};

// The largest record a run from Python keeps in memory.
constexpr double kMaxRecordBytes = 4.0 * 1024.0 * 1024.0 * 1024.0;

// Keeps a run's rows in one flat block (no vector per row).
class ArrayRecorder : public build::Recorder {
 public:
  void begin(const std::vector<std::string>& columns) override { m_columns = columns; }
  void row(const std::vector<double>& values) override {
    m_values.insert(m_values.end(), values.begin(), values.end());
  }
  const std::vector<std::string>& columns() const { return m_columns; }
  py::array_t<double> array() const {
    const auto cols = static_cast<py::ssize_t>(m_columns.size());
    const py::ssize_t rows = cols ? static_cast<py::ssize_t>(m_values.size()) / cols : 0;
    py::array_t<double> a({rows, cols});
    if (!m_values.empty())
      std::memcpy(a.mutable_data(), m_values.data(), m_values.size() * sizeof(double));
    return a;
  }

 private:
  std::vector<std::string> m_columns;
  std::vector<double> m_values;
};

Case parse(const std::optional<std::string>& text, const std::string& path,
           const std::vector<std::string>& overrides) {
  return text ? parseCase(*text, path, overrides) : loadCase(path, overrides);
}

py::dict caseInfo(const std::optional<std::string>& text, const std::string& path,
                  const std::vector<std::string>& overrides) {
  const Case c = parse(text, path, overrides);
  py::dict d;
  d["name"] = c.name;
  d["path"] = c.path;
  d["folder"] = c.folder;
  d["duration"] = c.simulation.duration;
  d["dt"] = c.simulation.dt;
  return d;
}

// A progress callback of Python called from the core's thread: the GIL taken for the call; a
// False returned or an exception raised stops the computation (the exception is raised again
// when the computation has returned).
class PythonProgress {
 public:
  PythonProgress(py::object callback, std::atomic<bool>* cancel)
      : m_callback(std::move(callback)), m_cancel(cancel) {}
  template <class... A>
  void operator()(A... args) {
    if (m_callback.is_none())
      return;
    py::gil_scoped_acquire gil;
    if (m_error)
      return;
    try {
      const py::object r = m_callback(args...);
      if (!r.is_none() && !r.cast<bool>())
        m_cancel->store(true);
    } catch (py::error_already_set& e) {
      m_error.emplace(std::move(e));
      m_cancel->store(true);
    }
  }
  // With the GIL held: raises the callback's exception, if any.
  void rethrow() {
    if (m_error) {
      py::error_already_set e = std::move(*m_error);
      m_error.reset();
      throw e;
    }
  }

 private:
  py::object m_callback;
  std::atomic<bool>* m_cancel;
  std::optional<py::error_already_set> m_error;
};

py::tuple runCase(const std::optional<std::string>& text, const std::string& path,
                  const std::vector<std::string>& overrides, double statsFrom, int threads,
                  py::object progress, CancelToken* token, double progressInterval) {
  const Case c = parse(text, path, overrides);
  if (!(statsFrom >= 0.0) || statsFrom >= c.simulation.duration)
    throw InputError("the statistics must start within the run (0 <= stats_from < duration " +
                         std::to_string(c.simulation.duration) + " s)",
                     "", 0, "stats_from");
  if (threads < 1 || threads > 256)
    throw InputError("threads must be between 1 and 256", "", 0, "threads");
  if (!(progressInterval >= 0.0))
    throw InputError("the progress interval must not be negative", "", 0, "progress_interval");
  std::atomic<bool> ownFlag{false};
  std::atomic<bool>* cancel = token ? &token->flag : &ownFlag;
  PythonProgress callback(progress, cancel);
  ArrayRecorder recorder;
  build::RunSummary summary;
  std::string summaryJson;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    // The stage threads are the process's: back to one however the run ends.
    struct StageThreads {
      explicit StageThreads(int n) { setStageThreads(n); }
      ~StageThreads() { setStageThreads(1); }
      StageThreads(const StageThreads&) = delete;
      StageThreads& operator=(const StageThreads&) = delete;
    } stageThreads(threads);
    build::Run run(c);
    // The rows are kept in memory (the command line streams them to a file): refuse a record
    // that would not fit rather than fail part way.
    const double every = std::max(c.output.every, c.simulation.dt);
    const double bytes = (std::floor(c.simulation.duration / every) + 2.0) *
                         static_cast<double>(run.columns().size()) * sizeof(double);
    if (bytes > kMaxRecordBytes) {
      std::ostringstream msg;
      msg << "the record would take " << bytes / (1024.0 * 1024.0 * 1024.0)
          << " GiB in memory (at most " << kMaxRecordBytes / (1024.0 * 1024.0 * 1024.0)
          << "): record less often (output.every) or run it with `seaway run`, which streams"
             " the rows to a file";
      throw InputError(msg.str(), c.path, 0, "output.every");
    }
    warnings = run.built().warnings;
    build::RunOptions opt;
    opt.statsFrom = statsFrom;
    opt.cancel = cancel;
    opt.progressInterval = progressInterval;
    if (!progress.is_none())
      opt.progress = [&](double t, double duration) { callback(t, duration); };
    summary = run.execute(recorder, opt);
    std::ostringstream json;
    build::writeSummaryJson(json, c, run.built(), summary);
    summaryJson = json.str();
  }
  callback.rethrow();
  return py::make_tuple(recorder.columns(), recorder.array(), summaryJson,
                        dynamics::stopReasonName(summary.reason), summary.message, warnings);
}

// The rows as `seaway run` writes its timeseries.csv (the same recorder), atomically.
void writeCsv(const std::string& path, const std::vector<std::string>& columns,
              py::array_t<double, py::array::c_style | py::array::forcecast> data) {
  if (data.ndim() != 2 || data.shape(1) != static_cast<py::ssize_t>(columns.size()))
    throw InputError("the data must have one column per name", path);
  AtomicFile file(path);
  build::CsvRecorder recorder(file.stream());
  recorder.begin(columns);
  std::vector<double> row(columns.size());
  const double* p = data.data();
  for (py::ssize_t r = 0; r < data.shape(0); ++r) {
    std::copy(p + r * data.shape(1), p + (r + 1) * data.shape(1), row.begin());
    recorder.row(row);
  }
  recorder.end();
  file.commit();
}

py::array_t<double> matrix6(const Mat6& m) {
  py::array_t<double> a({6, 6});
  auto v = a.mutable_unchecked<2>();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      v(i, j) = m(i, j);
  return a;
}

py::dict hydrostatics(const std::string& hull, double scale, std::optional<double> draft,
                      double heel, double trim, std::optional<double> kg, double rho,
                      std::optional<double> lpp, double midship,
                      const std::vector<double>& gzHeels) {
  if (!(scale > 0.0))
    throw InputError("the scale must be positive", "", 0, "scale");
  if (!(rho > 0.0))
    throw InputError("the density must be positive", "", 0, "rho");
  if (!(std::abs(heel) < 0.5 * kPi) || !(std::abs(trim) < 0.5 * kPi))
    throw InputError("heel and trim must lie strictly between -pi/2 and pi/2", "", 0, "heel");
  if (draft && !(*draft > 0.0))
    throw InputError("the draft must be positive (from the lowest point of the hull)", "", 0,
                     "draft");
  if (lpp && !(*lpp > 0.0))
    throw InputError("Lpp must be positive", "", 0, "lpp");
  if (!gzHeels.empty() && !kg)
    throw InputError("a GZ curve needs the centre of gravity: give kg", "", 0, "gz_heels");
  geometry::Hydrostatics h;
  std::vector<geometry::GzPoint> gz;
  {
    py::gil_scoped_release release;
    const geometry::Mesh mesh = geometry::loadHull(hull, scale);
    if (mesh.empty())
      throw InputError("the hull has no faces", hull);
    const double d = draft ? *draft : geometry::designDraft(mesh);
    if (!(d > 0.0))
      throw InputError("the mesh has no part below z = 0: give the draft", hull, 0, "draft");
    if (d > mesh.bounds().max.z() - geometry::baselineZ(mesh))
      throw InputError("the draft exceeds the height of the hull", hull, 0, "draft");
    geometry::HydrostaticsOptions opt;
    opt.rho = rho;
    opt.kg = kg;
    opt.lpp = lpp;
    opt.midshipX = midship;
    h = geometry::hydrostatics(mesh, {d, heel, trim}, opt);
    if (!gzHeels.empty()) {
      const geometry::Hydrostatics upright = geometry::hydrostatics(mesh, {d, 0.0, trim}, opt);
      geometry::FloatOptions fopt;
      fopt.rho = rho;
      gz = geometry::gzCurve(mesh, upright.displacement, upright.centreOfGravity, gzHeels, fopt);
    }
  }
  py::dict r;
  r["hull"] = hull;
  r["rho_kg_m3"] = rho;
  r["draft_m"] = h.position.draft;
  r["heel_rad"] = h.position.heel;
  r["trim_rad"] = h.position.trim;
  r["z_baseline_m"] = h.zBaseline;
  r["volume_m3"] = h.volume;
  r["displacement_kg"] = h.displacement;
  r["lcb_m"] = h.lcb;
  r["tcb_m"] = h.tcb;
  r["vcb_m"] = h.vcb;
  r["kb_m"] = h.kb;
  r["awp_m2"] = h.waterplaneArea;
  r["lcf_m"] = h.lcf;
  r["tcf_m"] = h.tcf;
  r["it_m4"] = h.it;
  r["il_m4"] = h.il;
  r["bmt_m"] = h.bmt;
  r["bml_m"] = h.bml;
  r["kmt_m"] = h.kmt;
  r["kml_m"] = h.kml;
  r["kg_m"] = kg ? py::cast(*kg) : py::none();
  r["gmt_m"] = h.gmt;
  r["gml_m"] = h.gml;
  r["cb"] = h.cb;
  r["cm"] = h.cm;
  r["cw"] = h.cw;
  r["cp"] = h.cp;
  r["wetted_area_m2"] = h.wettedArea;
  r["midship_area_m2"] = h.midshipArea;
  r["wetted_length_m"] = h.wettedLength;
  r["wetted_beam_m"] = h.wettedBeam;
  r["wetted_depth_m"] = h.wettedDepth;
  r["closure_error_m2"] = h.closureError;
  r["restoring_matrix"] = matrix6(h.restoring);
  if (!gz.empty()) {
    py::list heels, arms, converged;
    for (const geometry::GzPoint& p : gz) {
      heels.append(p.heel);
      arms.append(p.gz);
      converged.append(p.converged);
    }
    r["gz_heel_rad"] = heels;
    r["gz_m"] = arms;
    r["gz_converged"] = converged;
  }
  return r;
}

// The panel method on a hull (a mesh file or a generator), as `seaway bem`: arrays in Seaway's
// convention (e^{+i omega t}, A[i][j] the force in i per acceleration of j); the package turns
// them into a dataset laid out as Capytaine's.
py::dict bem(const std::string& hull, const std::vector<double>& omegas,
             const std::vector<double>& headings, double depth, bool lid, bool limits, double rho,
             double g, std::optional<double> draft, double scale, const std::string& symmetry) {
  if (omegas.empty())
    throw InputError("give at least one frequency", "", 0, "omegas");
  for (double w : omegas)
    if (!(w > 0.0) || !std::isfinite(w))
      throw InputError("frequencies must be positive and finite", "", 0, "omegas");
  if (headings.empty())
    throw InputError("give at least one heading", "", 0, "headings");
  for (double b : headings)
    if (!std::isfinite(b))
      throw InputError("headings must be finite", "", 0, "headings");
  if (!(depth > 0.0))
    throw InputError("the depth must be positive (or inf)", "", 0, "depth");
  if (!(rho > 0.0))
    throw InputError("the density must be positive", "", 0, "rho");
  if (!(g > 0.0) || !std::isfinite(g))
    throw InputError("gravity must be positive", "", 0, "g");
  if (!(scale > 0.0))
    throw InputError("the scale must be positive", "", 0, "scale");
  if (draft && !(*draft > 0.0))
    throw InputError("the draft must be positive", "", 0, "draft");
  if (symmetry != "auto" && symmetry != "on" && symmetry != "off")
    throw InputError("'" + symmetry + "' is not auto, on or off", "", 0, "symmetry");
  hydro::BemResult result;
  geometry::Hydrostatics hs;
  {
    py::gil_scoped_release release;
    geometry::Mesh mesh = geometry::loadHull(hull, scale);
    if (draft)
      mesh.translate(Vec3(0.0, 0.0, -(mesh.bounds().min.z() + *draft)));
    const geometry::Mesh wetted = hydro::wettedSurface(mesh);
    if (wetted.empty())
      throw InputError("no part of the hull lies below the free surface", hull, 0, "draft");
    hydro::BemOptions options;
    options.rho = rho;
    options.g = g;
    options.lid = lid;
    options.limits = limits;
    options.useSymmetry = symmetry != "off";
    options.requireSymmetry = symmetry == "on";
    options.depth = std::isfinite(depth) ? depth : waves::kInfiniteDepth;
    result = hydro::solveBem(wetted, omegas, headings, options);
    geometry::HydrostaticsOptions hopts;
    hopts.rho = rho;
    hopts.g = g;
    hs = geometry::hydrostatics(mesh, {-mesh.bounds().min.z(), 0.0, 0.0}, hopts);
  }
  const auto nw = static_cast<py::ssize_t>(result.frequencies.size());
  const auto nh = static_cast<py::ssize_t>(headings.size());
  py::array_t<double> omega(nw), k(nw), a({nw, py::ssize_t{6}, py::ssize_t{6}}),
      b({nw, py::ssize_t{6}, py::ssize_t{6}});
  using C = std::complex<double>;
  py::array_t<C> x({nw, nh, py::ssize_t{6}}), fk({nw, nh, py::ssize_t{6}}),
      sc({nw, nh, py::ssize_t{6}});
  auto vo = omega.mutable_unchecked<1>();
  auto vk = k.mutable_unchecked<1>();
  auto va = a.mutable_unchecked<3>();
  auto vb = b.mutable_unchecked<3>();
  auto vx = x.mutable_unchecked<3>();
  auto vf = fk.mutable_unchecked<3>();
  auto vs = sc.mutable_unchecked<3>();
  for (py::ssize_t w = 0; w < nw; ++w) {
    const hydro::BemFrequency& f = result.frequencies[static_cast<std::size_t>(w)];
    vo(w) = f.omega;
    vk(w) = f.waveNumber;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        va(w, i, j) = f.addedMass(i, j);
        vb(w, i, j) = f.damping(i, j);
      }
    for (py::ssize_t h = 0; h < nh; ++h)
      for (int i = 0; i < 6; ++i) {
        const auto hi = static_cast<std::size_t>(h);
        vx(w, h, i) = f.excitation[hi](i);
        vf(w, h, i) = f.froudeKrylov[hi](i);
        vs(w, h, i) = f.scattering[hi](i);
      }
  }
  py::dict r;
  r["omega"] = omega;
  r["wavenumber"] = k;
  r["wave_direction"] = headings;
  r["added_mass"] = a;
  r["radiation_damping"] = b;
  r["excitation"] = x;
  r["froude_krylov"] = fk;
  r["scattering"] = sc;
  r["added_mass_zero"] =
      result.addedMassZero ? py::object(matrix6(*result.addedMassZero)) : py::object(py::none());
  r["added_mass_infinite"] = result.addedMassInfinite
                                 ? py::object(matrix6(*result.addedMassInfinite))
                                 : py::object(py::none());
  r["hydrostatic_stiffness"] = matrix6(hs.restoring);
  r["volume_m3"] = hs.volume;
  r["centre_of_buoyancy"] = std::vector<double>{hs.centreOfBuoyancy.x(), hs.centreOfBuoyancy.y(),
                                                hs.centreOfBuoyancy.z()};
  r["panels"] = result.panels;
  r["unknowns"] = result.unknowns;
  r["symmetric"] = result.symmetric;
  r["rho"] = rho;
  r["g"] = g;
  r["water_depth"] = depth;
  return r;
}

// The RAO table of a case as `seaway rao` writes it (CSV text) and where its coefficients
// came from.
py::tuple raos(const std::optional<std::string>& text, const std::string& path,
               const std::vector<std::string>& overrides, const std::vector<double>& headings,
               std::optional<double> waveAmplitude) {
  const Case c = parse(text, path, overrides);
  std::string csv;
  analysis::CaseRaos r;
  {
    py::gil_scoped_release release;
    r = analysis::caseRaos(c, headings, waveAmplitude);
    csv = analysis::raoCsv(r);
  }
  return py::make_tuple(csv, r.source, r.unconverged);
}

// The hull-girder load RAOs of a case (`seaway rao --loads`): the table's CSV text, the
// closure past the bow and the mass distribution's and the ship's radii of gyration.
py::tuple loadRaos(const std::optional<std::string>& text, const std::string& path,
                   const std::vector<std::string>& overrides, const std::vector<double>& headings,
                   std::optional<double> waveAmplitude) {
  const Case c = parse(text, path, overrides);
  std::string csv;
  analysis::CaseLoadRaos r;
  {
    py::gil_scoped_release release;
    r = analysis::caseLoadRaos(c, headings, waveAmplitude);
    csv = analysis::loadRaoCsv(r);
  }
  const std::vector<double> radii{r.radii.x(), r.radii.y(), r.radii.z()};
  const std::vector<double> shipRadii{r.shipRadii.x(), r.shipRadii.y(), r.shipRadii.z()};
  return py::make_tuple(csv, r.worstClosure, radii, shipRadii);
}

// The hull girder's natural modes of a case (`seaway modes`): the --csv and --json texts.
py::tuple modes(const std::optional<std::string>& text, const std::string& path,
                const std::vector<std::string>& overrides) {
  const Case c = parse(text, path, overrides);
  std::string csv, json;
  {
    py::gil_scoped_release release;
    const build::HullModes hm = build::caseHullModes(c);
    csv = build::hullModesCsv(hm);
    json = build::hullModesJson(hm);
  }
  return py::make_tuple(csv, json);
}

// Sweeps through the manifest (analysis/sweep_manifest.h): plan into a folder, run entries (on
// any engine: this process, Dask workers), merge into DIR/sweep.csv, as `seaway sweep` does.
py::dict sweepPlan(const std::string& sweepPath, const std::string& dir) {
  analysis::SweepManifest m;
  {
    py::gil_scoped_release release;
    analysis::SweepSpec spec = analysis::loadSweep(sweepPath);
    spec.path = std::filesystem::absolute(spec.path).lexically_normal().string();
    m = analysis::planSweep(spec);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw InputError("cannot make the output folder: " + ec.message(), dir, 0, "out");
    for (const char* name : {"manifest.json", "sweep.csv"}) {
      const auto out = std::filesystem::weakly_canonical(std::filesystem::path(dir) / name);
      for (const std::string& in : {sweepPath, m.spec.casePath})
        if (std::filesystem::exists(in) &&
            std::filesystem::weakly_canonical(std::filesystem::path(in)) == out)
          throw InputError("the output would overwrite an input", out.string(), 0, "out");
    }
    analysis::writeManifest(dir, m);
  }
  py::list hashes;
  for (const analysis::ManifestEntry& e : m.entries)
    hashes.append(e.hash);
  py::dict r;
  r["entries"] = m.entries.size();
  r["hashes"] = hashes;
  r["version"] = m.version;
  return r;
}

// Runs one entry of a planned sweep in this thread and writes its result (the bytes any engine
// writes); skips it when its result is there already. Returns its exit status.
int sweepRunEntry(const std::string& dir, std::size_t index) {
  py::gil_scoped_release release;
  const analysis::SweepManifest m = analysis::readManifest(dir);
  if (index >= m.entries.size())
    throw InputError("the manifest has " + std::to_string(m.entries.size()) + " entries", dir, 0,
                     "index");
  const analysis::ManifestEntry& e = m.entries[index];
  if (const auto done = analysis::readResult(dir, e.hash))
    return done->exitStatus;
  const analysis::CaseResult r = analysis::runEntry(m, e);
  analysis::writeResult(dir, r);
  return r.exitStatus;
}

py::list sweepMissing(const std::string& dir) {
  std::vector<std::size_t> missing;
  {
    py::gil_scoped_release release;
    missing = analysis::missingEntries(dir, analysis::readManifest(dir));
  }
  py::list l;
  for (std::size_t i : missing)
    l.append(i);
  return l;
}

// Runs the missing entries here on `jobs` threads (the local engine).
std::size_t sweepRunLocal(const std::string& dir, int jobs, py::object progress,
                          CancelToken* token) {
  if (jobs < 1 || jobs > 256)
    throw InputError("jobs must be between 1 and 256", "", 0, "jobs");
  std::atomic<bool> ownFlag{false};
  std::atomic<bool>* cancel = token ? &token->flag : &ownFlag;
  PythonProgress callback(progress, cancel);
  std::size_t ran = 0;
  {
    py::gil_scoped_release release;
    const analysis::SweepManifest m = analysis::readManifest(dir);
    ran = analysis::runEntries(
        dir, m, analysis::missingEntries(dir, m), jobs,
        [&](std::size_t done, std::size_t total) { callback(done, total); }, cancel);
  }
  callback.rethrow();
  return ran;
}

// Writes DIR/sweep.csv (and DIR/sweep_stats.csv with seeds) from the finished results; returns
// the number of entries still missing.
std::size_t sweepMerge(const std::string& dir) {
  py::gil_scoped_release release;
  const analysis::SweepManifest m = analysis::readManifest(dir);
  const std::vector<analysis::SweepPoint> points = analysis::collectPoints(dir, m);
  {
    AtomicFile out(std::filesystem::path(dir) / "sweep.csv");
    analysis::writeSweepCsv(out.stream(), m.spec, points);
    out.commit();
  }
  if (!m.spec.seeds.empty()) {
    AtomicFile out(std::filesystem::path(dir) / "sweep_stats.csv");
    analysis::writeSeedStatsCsv(out.stream(), m.spec, points);
    out.commit();
  }
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const auto& p) { return p.missing; }));
}

// An assessment in the frequency domain (seaway assess): per variant the limiting Hs
// [speed][heading][tz][criterion], the operable fractions [speed][heading][criterion] and
// overall [speed][heading].
py::dict assess(const std::string& path) {
  analysis::Assessment a;
  std::vector<std::vector<analysis::OperabilityCase>> results;
  {
    py::gil_scoped_release release;
    a = analysis::loadAssessment(path);
    for (const analysis::Variant& v : a.variants)
      results.push_back(analysis::operability(v.ship, a.scatter, a.speeds, a.headings, a.points,
                                              a.criteria, a.frequencies));
  }
  const auto nv = static_cast<py::ssize_t>(a.variants.size());
  const auto ns = static_cast<py::ssize_t>(a.speeds.size());
  const auto nh = static_cast<py::ssize_t>(a.headings.size());
  const auto nt = static_cast<py::ssize_t>(a.scatter.tz.size());
  const auto nc = static_cast<py::ssize_t>(a.criteria.size());
  py::array_t<double> hs({nv, ns, nh, nt, nc}), operable({nv, ns, nh, nc}), overall({nv, ns, nh});
  auto vh = hs.mutable_unchecked<5>();
  auto vo = operable.mutable_unchecked<4>();
  auto va = overall.mutable_unchecked<3>();
  for (py::ssize_t v = 0; v < nv; ++v)
    for (const analysis::OperabilityCase& oc : results[static_cast<std::size_t>(v)]) {
      py::ssize_t s = 0, h = 0;
      while (s < ns && a.speeds[static_cast<std::size_t>(s)] != oc.speed)
        ++s;
      while (h < nh && a.headings[static_cast<std::size_t>(h)] != oc.heading)
        ++h;
      if (s == ns || h == nh)
        throw Error("an operability result of an unknown speed or heading");
      for (py::ssize_t t = 0; t < nt; ++t)
        for (py::ssize_t c = 0; c < nc; ++c)
          vh(v, s, h, t, c) =
              oc.limitingHs[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)];
      for (py::ssize_t c = 0; c < nc; ++c)
        vo(v, s, h, c) = oc.operable[static_cast<std::size_t>(c)];
      va(v, s, h) = oc.overall;
    }
  py::list variants, criteria, limits;
  for (const analysis::Variant& v : a.variants)
    variants.append(v.name);
  for (const analysis::Criterion& c : a.criteria) {
    criteria.append(c.name);
    limits.append(c.limit);
  }
  py::dict r;
  r["variant"] = variants;
  r["speed"] = a.speeds;
  r["heading"] = a.headings;
  r["tz"] = a.scatter.tz;
  r["hs"] = a.scatter.hs;
  r["criterion"] = criteria;
  r["limit"] = limits;
  r["limiting_hs"] = hs;
  r["operable"] = operable;
  r["overall"] = overall;
  py::list notes;
  for (const std::string& n : a.scatter.notes)
    notes.append(n);
  r["scatter_notes"] = notes;
  r["scatter_path"] = a.scatter.path;
  return r;
}

// The time domain's check of an assessment's conditions (seaway assess --time): per variant
// and condition the criteria over the seeds pooled and the frequency domain's at the same sea
// state; each run's records kept under `folder`/runs, so a later call resumes.
py::list assessTime(const std::string& path, const std::string& folder, int jobs,
                    py::object progress) {
  if (jobs < 1 || jobs > 256)
    throw InputError("jobs must be between 1 and 256", "", 0, "jobs");
  std::atomic<bool> unused{false};
  PythonProgress callback(progress, &unused);
  analysis::Assessment a;
  std::vector<analysis::ConditionResult> results;
  {
    py::gil_scoped_release release;
    a = analysis::loadAssessment(path);
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
      throw InputError("cannot make the output folder: " + ec.message(), folder, 0, "out");
    results = analysis::timeDomainConditions(
        a, folder, jobs,
        [&](int done, int total, double seconds) { callback(done, total, seconds); });
  }
  callback.rethrow();
  py::list out;
  for (const analysis::ConditionResult& r : results) {
    py::dict td, fd;
    for (std::size_t k = 0; k < a.criteria.size(); ++k) {
      td[py::str(a.criteria[k].name)] = r.timeDomain[k];
      fd[py::str(a.criteria[k].name)] = r.frequencyDomain[k];
    }
    py::dict d;
    d["variant"] = r.variant;
    d["speed"] = r.condition.speed;
    d["heading"] = r.condition.heading;
    d["hs"] = r.condition.hs;
    d["tz"] = r.condition.tz;
    d["time_domain"] = td;
    d["frequency_domain"] = fd;
    d["frequency_domain_why"] = r.frequencyDomainWhy;
    d["operable"] = r.operable;
    d["stop"] = r.stop;
    d["runs_done"] = r.runsDone;
    out.append(d);
  }
  return out;
}

void translate(std::exception_ptr p) {
  try {
    if (p)
      std::rethrow_exception(p);
  } catch (const InputError& e) {
    py::object instance = py::reinterpret_borrow<py::object>(g_inputError)(e.what());
    instance.attr("file") = e.file();
    instance.attr("line") = e.line();
    instance.attr("key") = e.key();
    instance.attr("detail") = e.detail();
    PyErr_SetObject(g_inputError, instance.ptr());
  } catch (const Error& e) {
    PyErr_SetString(g_error, e.what());
  }
}

}  // namespace
}  // namespace seaway::python

PYBIND11_MODULE(_seaway, m) {
  using namespace seaway::python;
  m.doc() = "Seaway's core: cases, runs, hydrostatics, the panel method, RAOs, sweeps";
  m.attr("__version__") = seaway::kVersion;
  m.attr("GRAVITY") = seaway::kGravity;
  m.attr("RHO_SEA_WATER") = seaway::kRhoSeaWater;
  g_error = PyErr_NewException("seaway.Error", PyExc_RuntimeError, nullptr);
  PyObject* bases = PyTuple_Pack(2, g_error, PyExc_ValueError);
  g_inputError = PyErr_NewException("seaway.InputError", bases, nullptr);
  Py_DECREF(bases);
  m.attr("Error") = py::reinterpret_borrow<py::object>(g_error);
  m.attr("InputError") = py::reinterpret_borrow<py::object>(g_inputError);
  py::register_exception_translator(&translate);

  py::class_<CancelToken>(m, "CancelToken", "A flag to stop a run or a sweep from another thread.")
      .def(py::init<>())
      .def("cancel", [](CancelToken& t) { t.flag.store(true); })
      .def_property_readonly("cancelled", [](const CancelToken& t) { return t.flag.load(); });

  m.def("case_info", &caseInfo, py::arg("text"), py::arg("path"), py::arg("overrides"));
  m.def("run_case", &runCase, py::arg("text"), py::arg("path"), py::arg("overrides"),
        py::arg("stats_from"), py::arg("threads"), py::arg("progress"), py::arg("cancel"),
        py::arg("progress_interval"));
  m.def("write_csv", &writeCsv, py::arg("path"), py::arg("columns"), py::arg("data"));
  m.def("hydrostatics", &hydrostatics, py::arg("hull"), py::arg("scale"), py::arg("draft"),
        py::arg("heel"), py::arg("trim"), py::arg("kg"), py::arg("rho"), py::arg("lpp"),
        py::arg("midship"), py::arg("gz_heels"));
  m.def("bem", &bem, py::arg("hull"), py::arg("omegas"), py::arg("headings"), py::arg("depth"),
        py::arg("lid"), py::arg("limits"), py::arg("rho"), py::arg("g"), py::arg("draft"),
        py::arg("scale"), py::arg("symmetry"));
  m.def("raos", &raos, py::arg("text"), py::arg("path"), py::arg("overrides"), py::arg("headings"),
        py::arg("wave_amplitude"));
  m.def("load_raos", &loadRaos, py::arg("text"), py::arg("path"), py::arg("overrides"),
        py::arg("headings"), py::arg("wave_amplitude"));
  m.def("modes", &modes, py::arg("text"), py::arg("path"), py::arg("overrides"));
  m.def("sweep_plan", &sweepPlan, py::arg("sweep"), py::arg("out"));
  m.def("sweep_run_entry", &sweepRunEntry, py::arg("out"), py::arg("index"));
  m.def("sweep_missing", &sweepMissing, py::arg("out"));
  m.def("sweep_run_local", &sweepRunLocal, py::arg("out"), py::arg("jobs"), py::arg("progress"),
        py::arg("cancel"));
  m.def("sweep_merge", &sweepMerge, py::arg("out"));
  m.def("assess", &assess, py::arg("path"));
  m.def("assess_time", &assessTime, py::arg("path"), py::arg("out"), py::arg("jobs"),
        py::arg("progress"));
}
