#include "seaway/build/run.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "../common/fnv.h"
#include "seaway/atomic_file.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/build/roll_damping_section.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/json.h"
#include "seaway/waves/wave_field.h"

namespace seaway::build {

using dynamics::StepStatus;
using dynamics::stopReasonName;
using system::ForceModel;
using system::ModelSlot;
using system::RunStateReader;
using system::ShipKinematics;
using system::StageContext;

void ChannelStats::add(double v) {
  if (count == 0) {
    min = max = v;
  } else {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  maxAbs = std::max(maxAbs, std::abs(v));
  sum += v;
  sumSq += v * v;
  ++count;
}

double ChannelStats::rms() const {
  return count ? std::sqrt(sumSq / static_cast<double>(count)) : 0.0;
}

double ChannelStats::std() const {
  if (count < 2)
    return 0.0;
  const double m = mean();
  return std::sqrt(std::max(0.0, sumSq / static_cast<double>(count) - m * m));
}

void CsvRecorder::begin(const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    m_out << (i ? "," : "") << columns[i];
  m_out << "\n";
}

void CsvRecorder::row(const std::vector<double>& values) {
  m_out << std::setprecision(9);
  for (std::size_t i = 0; i < values.size(); ++i)
    m_out << (i ? "," : "") << values[i];
  m_out << "\n";
  if (++m_rows % 1000 == 0)
    m_out.flush();
}

void CsvRecorder::end() {
  m_out.flush();
}

int MemoryRecorder::column(const std::string& name) const {
  for (std::size_t i = 0; i < m_columns.size(); ++i) {
    if (m_columns[i] == name)
      return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> MemoryRecorder::series(const std::string& name) const {
  const int c = column(name);
  std::vector<double> out;
  if (c < 0)
    return out;
  out.reserve(m_rows.size());
  for (const auto& r : m_rows)
    out.push_back(r[static_cast<std::size_t>(c)]);
  return out;
}

std::vector<std::string> standardColumns() {
  return {"time_s",           "surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg",
          "wave_elevation_m", "u_m_s",   "v_m_s",  "w_m_s",   "p_deg_s",  "q_deg_s",   "r_deg_s"};
}

Run::Run(const Case& c) : Run(c, buildModel(c)) {}

Run::Run(const Case& c, BuiltModel built) : m_case(c), m_built(std::move(built)) {
  m_sim = std::make_unique<Simulator>(*m_built.model, c.simulation.integrator);
  for (std::size_t i = 0; i < m_built.model->forces.size(); ++i)
    if (const auto* loads =
            dynamic_cast<const HullGirderLoads*>(m_built.model->forces[i].model.get())) {
      m_loads = loads;
      m_loadsSlot = i;
    }
  Vec6 eta0 = m_built.equilibrium + c.ship.initialOffset;
  m_state = m_sim->initialState(eta0, c.ship.initialVelocity);
}

std::vector<std::string> Run::columns() const {
  std::vector<std::string> cols = standardColumns();
  for (const ModelSlot& s : m_built.model->forces) {
    for (const std::string& n : s.model->outputNames())
      cols.push_back(n);
  }
  for (const OutputPoint& p : m_case.output.points) {
    cols.push_back(p.name + "_vertical_m");
    cols.push_back(p.name + "_vertical_acceleration_m_s2");
    cols.push_back(p.name + "_lateral_acceleration_m_s2");
  }
  if (m_loads)
    for (const std::string& n : m_loads->columns())
      cols.push_back(n);
  return cols;
}

const Vec6& Run::accelerations() {
  // Once per state: a second call at the same instant (the row's points and loads, then the
  // panels' pressure) reads it back.
  if (m_xDot.size() == m_state.x.size() && m_xAtDerivative.size() == m_state.x.size() &&
      m_tAtDerivative == m_state.t && m_xAtDerivative == m_state.x)
    return m_nuDot;
  if (m_xDot.size() != m_state.x.size())
    m_xDot.resize(m_state.x.size());
  m_sim->derivative(m_state, m_xDot);
  m_xAtDerivative = m_state.x;
  m_tAtDerivative = m_state.t;
  m_nuDot = m_xDot.segment<6>(m_state.nq);
  return m_nuDot;
}

void Run::pointValues(const ShipKinematics& kin, std::vector<double>& values) {
  // The point's acceleration in the inertial frame, in body components: v' + w x v + w' x r +
  // w x (w x r) with (v, w) = nu at the body origin; vertical: its earth z; lateral: the force
  // per unit mass a - g along the body's y axis (what a lashing or an accelerometer takes).
  const Vec6 nuDot = m_nuDot;
  const Vec3 v = kin.nu.head<3>(), w = kin.nu.tail<3>();
  const Vec3 vDot = nuDot.head<3>(), wDot = nuDot.tail<3>();
  const Vec3 gB = kin.R_EB.transpose() * Vec3(0.0, 0.0, -m_built.model->g);
  const Mat3 R0 = rotationEB(m_built.equilibrium[kRoll], m_built.equilibrium[kPitch], 0.0);
  for (const OutputPoint& p : m_case.output.points) {
    const Vec3& r = p.position;
    const Vec3 a = vDot + w.cross(v) + wDot.cross(r) + w.cross(w.cross(r));
    values.push_back(kin.eta[kHeave] - m_built.equilibrium[kHeave] + (kin.R_EB * r).z() -
                     (R0 * r).z());
    values.push_back((kin.R_EB * a).z());
    values.push_back((a - gB).y());
  }
}

void Run::currentRow(std::vector<double>& values) {
  const Model& m = *m_built.model;
  const ShipKinematics kin = m_sim->kinematics(m_state);
  const double t = m_state.t;
  const double c = std::cos(m.course), s = std::sin(m.course);
  // Position relative to the steadily moving reference on the course.
  const double dx = kin.eta[0] - m.speed * t * c;
  const double dy = kin.eta[1] - m.speed * t * s;
  values.clear();
  values.push_back(t);
  values.push_back(dx * c + dy * s);
  values.push_back(-dx * s + dy * c);
  values.push_back(kin.eta[kHeave] - m_built.equilibrium[kHeave]);
  values.push_back(rad2deg(kin.eta[kRoll]));
  values.push_back(rad2deg(kin.eta[kPitch]));
  values.push_back(rad2deg(kin.eta[kYaw] - m.course));
  values.push_back(m.waves ? m.rampFactor(t) * m.waves->elevation(t, kin.eta[0], kin.eta[1]) : 0.0);
  for (int i = 0; i < 3; ++i)
    values.push_back(kin.nu[i]);
  for (int i = 3; i < 6; ++i)
    values.push_back(rad2deg(kin.nu[i]));
  // The commands of this instant (the bus holds those of the last integrator stage).
  m_sim->updateSignals(m_state, kin, m_state.x);
  m_sim->forEachModel(kin, m_state,
                      [&](const ModelSlot&, const ForceModel& fm, const StageContext& ctx) {
                        fm.outputs(ctx, values);
                      });
  // The accelerations of this instant (one more evaluation of the model per recorded row) for
  // the points and the loads.
  if (!m_case.output.points.empty() || m_loads)
    accelerations();
  if (!m_case.output.points.empty())
    pointValues(kin, values);
  if (m_loads) {
    m_loads->beginInstant();
    m_sim->forEachModel(
        kin, m_state, [&](const ModelSlot& slot, const ForceModel& fm, const StageContext& ctx) {
          m_loads->place(fm, ctx, slot.deviceOffset, m_xDot.segment(m_state.nq, m_state.nq));
        });
    m_loads->loads(m_state.data[m_loadsSlot], kin, m_nuDot, values);
  }
}

RunSummary Run::execute(Recorder& recorder, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  auto lastProgress = wall0;
  RunSummary summary;
  summary.columns = columns();
  summary.statsFrom = options.statsFrom;
  recorder.begin(summary.columns);
  const double dt = m_case.simulation.dt;
  const double duration = m_case.simulation.duration;
  const long nSteps = std::lround(duration / dt);
  const long every = std::max(1L, std::lround(m_case.output.every / dt));
  std::vector<double> row;
  row.reserve(summary.columns.size());
  // With checkpoints every row is kept (a checkpoint holds the record so far).
  const bool checkpointing = options.checkpointEvery > 0.0 && !options.checkpointPath.empty();
  if (checkpointing || !options.resumeFrom.empty())
    refuseCheckpointObstacles();
  std::vector<double> kept;
  // A row to the recorder and the statistics (the time is its first value).
  auto take = [&](const std::vector<double>& values) {
    recorder.row(values);
    if (values[0] + 1e-9 >= options.statsFrom) {
      for (std::size_t i = 1; i < values.size(); ++i)
        summary.stats[summary.columns[i]].add(values[i]);
    }
    if (checkpointing)
      kept.insert(kept.end(), values.begin(), values.end());
  };
  auto recordRow = [&]() {
    currentRow(row);
    take(row);
  };
  // A model that cannot go on while the row is made (a controller's FMU at its first
  // communication point) stops the run there, the record so far kept.
  auto record = [&]() {
    try {
      recordRow();
      return true;
    } catch (const ModelFailure& e) {
      summary.reason = StopReason::kFailed;
      std::ostringstream msg;
      msg << e.what() << " at t = " << m_state.t << " s";
      summary.message = msg.str();
      return false;
    }
  };
  long first = 1;
  bool going = true;
  if (!options.resumeFrom.empty()) {
    // The run so far from the checkpoint: its rows replayed (so the record and the statistics
    // come out as an uninterrupted run's), its state and the models' histories restored.
    std::vector<double> rows;
    const long done =
        loadCheckpoint(options.resumeFrom, options.fingerprint, summary.columns, rows);
    const std::size_t width = summary.columns.size();
    for (std::size_t r = 0; r + width <= rows.size(); r += width)
      take(std::vector<double>(rows.begin() + static_cast<long>(r),
                               rows.begin() + static_cast<long>(r + width)));
    summary.steps = done;
    first = done + 1;
  } else {
    going = record();
  }
  const long checkpointSteps =
      checkpointing ? std::max(1L, std::lround(options.checkpointEvery / dt)) : 0;
  for (long n = first; going && n <= nSteps; ++n) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      summary.reason = StopReason::kCancelled;
      summary.message = "cancelled";
      break;
    }
    const StepStatus st = m_sim->step(m_state, dt);
    if (!st.ok) {
      summary.reason = st.reason;
      std::ostringstream msg;
      msg << st.message;
      if (st.reason != StopReason::kFailed)  // a model's failure says when itself
        msg << " at t = " << m_state.t + dt << " s";
      summary.message = msg.str();
      if (st.reason != StopReason::kFailed)
        record();
      break;
    }
    ++summary.steps;
    if (n % every == 0)
      going = record();
    if (going && checkpointing && n % checkpointSteps == 0 && n < nSteps)
      saveCheckpoint(options.checkpointPath, options.fingerprint, summary.columns, n, kept);
    if (options.progress) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - lastProgress).count() > options.progressInterval) {
        options.progress(m_state.t, duration);
        lastProgress = now;
      }
    }
  }
  recorder.end();
  m_sim->finish(m_state);
  summary.simulatedTime = m_state.t;
  summary.wallTime = std::chrono::duration<double>(Clock::now() - wall0).count();
  summary.realtimeFactor = summary.wallTime > 0.0 ? summary.simulatedTime / summary.wallTime : 0.0;
  if (summary.reason == StopReason::kCompleted)
    summary.message = "completed";
  return summary;
}

namespace {

// The checkpoint file: "SEAWAYCK", a version, then numbers and strings in a fixed order
// (lengths as 64-bit counts, doubles as their 8 bytes; this machine's byte order, checked by
// a marker). Written atomically; read with every length checked against what is left.
constexpr char kCheckpointMagic[8] = {'S', 'E', 'A', 'W', 'A', 'Y', 'C', 'K'};
constexpr std::uint32_t kCheckpointVersion = 1;
constexpr double kByteOrderMarker = 1.0 / 3.0;

void putCount(std::ostream& out, std::uint64_t n) {
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
}
void putString(std::ostream& out, const std::string& s) {
  putCount(out, s.size());
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}
void putNumbers(std::ostream& out, const double* v, std::size_t n) {
  putCount(out, n);
  out.write(reinterpret_cast<const char*>(v), static_cast<std::streamsize>(n * sizeof(double)));
}

class CheckpointReader {
 public:
  explicit CheckpointReader(const std::string& path) : m_path(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw InputError("cannot read the checkpoint", path, 0, "--resume");
    m_bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  void bytes(void* out, std::size_t n) {
    if (m_bytes.size() - m_at < n)
      fail("it ends early (cut off?)");
    std::memcpy(out, m_bytes.data() + m_at, n);
    m_at += n;
  }
  std::uint64_t count(std::uint64_t most) {
    std::uint64_t n = 0;
    bytes(&n, sizeof n);
    if (n > most)
      fail("a length of " + std::to_string(n) + " is beyond what the file holds");
    return n;
  }
  std::string string() {
    std::string s(count(m_bytes.size() - m_at), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  std::vector<double> numbers() {
    std::vector<double> v(count((m_bytes.size() - m_at) / sizeof(double)));
    bytes(v.data(), v.size() * sizeof(double));
    return v;
  }
  bool atEnd() const { return m_at == m_bytes.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("not a usable checkpoint: " + why, m_path, 0, "--resume");
  }

 private:
  std::string m_path;
  std::string m_bytes;
  std::size_t m_at = 0;
};

}  // namespace

std::vector<double> Run::drawnState() const {
  std::vector<double> out, blob;
  const auto& forces = m_built.model->forces;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (!forces[i].model->drawsRunState())
      continue;
    blob.clear();
    m_state.data.save(i, blob);
    out.push_back(static_cast<double>(blob.size()));
    out.insert(out.end(), blob.begin(), blob.end());
  }
  return out;
}

void Run::restoreDrawnState(const std::vector<double>& numbers) {
  std::size_t at = 0;
  const auto& forces = m_built.model->forces;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (!forces[i].model->drawsRunState() || at >= numbers.size())
      continue;
    const auto n = static_cast<std::size_t>(numbers[at++]);
    if (n > numbers.size() - at)
      throw InputError("a drawn state of another run");
    RunStateReader in(numbers.data() + at, n);
    m_state.data.load(i, in);
    at += n;
  }
}

void Run::refuseCheckpointObstacles() const {
  for (const ModelSlot& slot : m_built.model->forces) {
    const std::string why = slot.model->checkpointObstacle();
    if (!why.empty())
      throw InputError("checkpoints cannot be used with this case: " + why, m_case.path, 0,
                       "--checkpoint-every");
  }
}

void Run::saveCheckpoint(const std::string& path, const std::string& fingerprint,
                         const std::vector<std::string>& columns, long done,
                         const std::vector<double>& rows) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.write(kCheckpointMagic, sizeof kCheckpointMagic);
  out.write(reinterpret_cast<const char*>(&kCheckpointVersion), sizeof kCheckpointVersion);
  out.write(reinterpret_cast<const char*>(&kByteOrderMarker), sizeof kByteOrderMarker);
  putString(out, fingerprint);
  putCount(out, columns.size());
  for (const std::string& c : columns)
    putString(out, c);
  putCount(out, static_cast<std::uint64_t>(done));
  const double t = m_state.t;
  putNumbers(out, &t, 1);
  putNumbers(out, m_state.x.data(), static_cast<std::size_t>(m_state.x.size()));
  std::vector<double> blob;
  m_sim->saveIntegrator(m_state, blob);
  putNumbers(out, blob.data(), blob.size());
  const auto& forces = m_built.model->forces;
  putCount(out, forces.size());
  for (std::size_t i = 0; i < forces.size(); ++i) {
    blob.clear();
    m_state.data.save(i, blob);
    putString(out, forces[i].model->name());
    putNumbers(out, blob.data(), blob.size());
  }
  putNumbers(out, rows.data(), rows.size());
  file.commit();
}

long Run::loadCheckpoint(const std::string& path, const std::string& fingerprint,
                         const std::vector<std::string>& columns, std::vector<double>& rows) {
  CheckpointReader in(path);
  char magic[sizeof kCheckpointMagic];
  in.bytes(magic, sizeof magic);
  if (std::memcmp(magic, kCheckpointMagic, sizeof magic) != 0)
    in.fail("not a Seaway checkpoint");
  std::uint32_t version = 0;
  in.bytes(&version, sizeof version);
  if (version != kCheckpointVersion)
    in.fail("version " + std::to_string(version) + " (this Seaway writes version " +
            std::to_string(kCheckpointVersion) + ")");
  double marker = 0.0;
  in.bytes(&marker, sizeof marker);
  if (marker != kByteOrderMarker)
    in.fail("written on a machine of another byte order");
  if (in.string() != fingerprint)
    in.fail("written for another case or other --set values (resume with the same ones)");
  const std::uint64_t nColumns = in.count(1u << 20);
  if (nColumns != columns.size())
    in.fail("its record has other columns");
  for (const std::string& c : columns)
    if (in.string() != c)
      in.fail("its record has other columns");
  const std::uint64_t done = in.count(std::uint64_t(1) << 62);
  const std::vector<double> t = in.numbers();
  const std::vector<double> x = in.numbers();
  if (t.size() != 1 || x.size() != static_cast<std::size_t>(m_state.x.size()))
    in.fail("its state has another size");
  const std::vector<double> simBlob = in.numbers();
  const std::uint64_t nModels = in.count(1u << 20);
  if (nModels != m_built.model->forces.size())
    in.fail("it holds other models");
  std::vector<std::vector<double>> blobs;
  for (const ModelSlot& slot : m_built.model->forces) {
    if (in.string() != slot.model->name())
      in.fail("it holds other models");
    blobs.push_back(in.numbers());
  }
  rows = in.numbers();
  if (!in.atEnd() || rows.size() % columns.size() != 0)
    in.fail("damaged (its record does not fill whole rows)");
  // Everything read: restore into a copy of the state, taken only when all of it is read.
  State restored = m_state;
  restored.t = t[0];
  restored.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  RunStateReader simIn(simBlob.data(), simBlob.size());
  m_sim->loadIntegrator(restored, simIn);
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    RunStateReader r(blobs[i].data(), blobs[i].size());
    restored.data.load(i, r);
    if (!r.done())
      in.fail("it holds more of '" + m_built.model->forces[i].model->name() + "' than it keeps");
  }
  m_state = std::move(restored);
  return static_cast<long>(done);
}

std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "";
  Fnv1a64 h;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    h.add(buf, static_cast<std::size_t>(in.gcount()));
  return h.hex();
}

void writeSummaryJson(std::ostream& o, const Case& c, const BuiltModel& built, const RunSummary& s,
                      const std::string& timeseriesPath) {
  std::ostringstream body;
  writeSummaryJson(body, c, built, s);
  std::string text = body.str();
  if (!timeseriesPath.empty()) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(timeseriesPath, ec);
    std::ostringstream entry;
    entry << "  \"timeseries\": {\"file\": "
          << jsonString(std::filesystem::path(timeseriesPath).filename().string())
          << ", \"bytes\": " << (ec ? 0 : bytes)
          << ", \"fnv1a64\": " << jsonString(fileHash(timeseriesPath)) << "},\n";
    text.insert(text.find('\n') + 1, entry.str());
  }
  o << text;
}

void writeSummaryJson(std::ostream& o, const Case& c, const BuiltModel& built,
                      const RunSummary& s) {
  auto stat = [&](const std::string& col) -> const ChannelStats* {
    auto it = s.stats.find(col);
    return it == s.stats.end() ? nullptr : &it->second;
  };
  auto field = [&](const char* key, double v, bool comma = true) {
    o << "  " << jsonString(key) << ": ";
    o << jsonNumber(v);
    if (comma)
      o << ",";
    o << "\n";
  };
  const ChannelStats* roll = stat("roll_deg");
  const ChannelStats* pitch = stat("pitch_deg");
  const ChannelStats* heave = stat("heave_m");
  o << "{\n";
  o << "  \"case\": " << jsonString(c.name) << ",\n";
  o << "  \"stop_reason\": " << jsonString(stopReasonName(s.reason)) << ",\n";
  o << "  \"message\": " << jsonString(s.message) << ",\n";
  field("max_abs_roll_deg", roll ? roll->maxAbs : 0.0);
  field("rms_roll_deg", roll ? roll->rms() : 0.0);
  field("std_roll_deg", roll ? roll->std() : 0.0);
  // 2 sigma: the mean of the highest third of the amplitudes of a narrow-band response.
  field("significant_roll_deg", roll ? 2.0 * roll->std() : 0.0);
  field("stats_from_s", s.statsFrom);
  field("max_abs_pitch_deg", pitch ? pitch->maxAbs : 0.0);
  field("rms_pitch_deg", pitch ? pitch->rms() : 0.0);
  field("max_abs_heave_m", heave ? heave->maxAbs : 0.0);
  field("rms_heave_m", heave ? heave->rms() : 0.0);
  field("simulated_time_s", s.simulatedTime);
  field("wall_time_s", s.wallTime);
  field("realtime_factor", s.realtimeFactor);
  field("steps", static_cast<double>(s.steps));
  field("displacement_t", built.model->body.mass / 1000.0);
  field("gmt_m", built.gmt);
  field("gml_m", built.gml);
  field("natural_period_heave_s", built.naturalPeriods[0]);
  field("natural_period_roll_s", built.naturalPeriods[1]);
  field("natural_period_pitch_s", built.naturalPeriods[2]);
  const CaseRollDamping* damping = rollDamping(*built.model);
  field("roll_damping_b1_nms", damping ? damping->b1() : 0.0);
  // Viscous roll damping as built: K = -(B1 p + B2 p|p| + B3 p^3), and Ikeda's estimate.
  o << "  \"roll_damping\": {\"b1_nms\": " << jsonNumber(damping ? damping->b1() : 0.0)
    << ", \"b2_nms2\": " << jsonNumber(damping ? damping->b2() : 0.0)
    << ", \"b3_nms3\": " << jsonNumber(damping ? damping->b3() : 0.0);
  if (damping && damping->ikeda) {
    const forces::IkedaResult& r = damping->ikedaEstimate;
    const forces::IkedaInput& in = damping->ikeda->input.ship;
    o << ",\n    \"ikeda\": {\"method\": "
      << jsonString(damping->ikeda->original ? "original" : "simplified")
      << ", \"amplitude_deg\": " << jsonNumber(rad2deg(in.rollAmplitude))
      << ", \"omega_rad_s\": " << jsonNumber(in.omega)
      << ", \"speed_m_s\": " << jsonNumber(in.speed)
      << ",\n      \"components_nms\": {\"friction\": " << jsonNumber(r.friction * r.scale)
      << ", \"wave\": " << jsonNumber(r.wave * r.scale)
      << ", \"eddy\": " << jsonNumber(r.eddy * r.scale)
      << ", \"lift\": " << jsonNumber(r.lift * r.scale)
      << ", \"bilge_keel\": " << jsonNumber(r.bilgeKeel * r.scale)
      << "},\n      \"total_nms\": " << jsonNumber(r.b44)
      << ", \"wave_from_radiation\": " << (damping->ikeda->waveFromRadiation ? "true" : "false")
      << ", \"counted_nms\": " << jsonNumber(damping->ikedaB44) << "}";
  }
  o << "},\n";
  o << "  \"warnings\": [";
  for (std::size_t i = 0; i < built.warnings.size(); ++i)
    o << (i ? ", " : "") << jsonString(built.warnings[i]);
  o << "],\n";
  o << "  \"channels\": {\n";
  bool first = true;
  for (const auto& [name, st] : s.stats) {
    o << (first ? "" : ",\n") << "    " << jsonString(name) << ": {\"max_abs\": ";
    o << jsonNumber(st.maxAbs);
    o << ", \"min\": ";
    o << jsonNumber(st.min);
    o << ", \"max\": ";
    o << jsonNumber(st.max);
    o << ", \"mean\": ";
    o << jsonNumber(st.mean());
    o << ", \"rms\": ";
    o << jsonNumber(st.rms());
    o << ", \"std\": ";
    o << jsonNumber(st.std());
    o << "}";
    first = false;
  }
  o << "\n  }\n}\n";
}

}  // namespace seaway::build
