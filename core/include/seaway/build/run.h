#pragma once
// A whole run: steps the simulator from its initial state to the end of the case, records
// rows at the output interval (streamed, so memory stays flat however long the run), keeps
// running statistics, reports progress, and can be cancelled from another thread.

#include <atomic>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/dynamics/simulator.h"

namespace seaway::build {

using dynamics::Simulator;
using dynamics::StopReason;
using system::State;

class HullGirderLoads;

// Running statistics of one recorded channel.
struct ChannelStats {
  double maxAbs = 0.0;
  double min = 0.0;
  double max = 0.0;
  double sum = 0.0;
  double sumSq = 0.0;
  long count = 0;
  void add(double v);
  double mean() const { return count ? sum / static_cast<double>(count) : 0.0; }
  double rms() const;  // about zero
  double std() const;  // about the mean
};

// Receives the recorded rows (columns named once).
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void begin(const std::vector<std::string>& columns) = 0;
  virtual void row(const std::vector<double>& values) = 0;
  virtual void end() {}
};

// Writes rows as CSV to a stream, flushing periodically.
class CsvRecorder : public Recorder {
 public:
  explicit CsvRecorder(std::ostream& out) : m_out(out) {}
  void begin(const std::vector<std::string>& columns) override;
  void row(const std::vector<double>& values) override;
  void end() override;

 private:
  std::ostream& m_out;
  long m_rows = 0;
};

// Keeps every row in memory (tests and short runs).
class MemoryRecorder : public Recorder {
 public:
  void begin(const std::vector<std::string>& columns) override { m_columns = columns; }
  void row(const std::vector<double>& values) override { m_rows.push_back(values); }
  int column(const std::string& name) const;
  std::vector<double> series(const std::string& name) const;
  const std::vector<std::vector<double>>& rows() const { return m_rows; }
  const std::vector<std::string>& columns() const { return m_columns; }

 private:
  std::vector<std::string> m_columns;
  std::vector<std::vector<double>> m_rows;
};

struct RunOptions {
  // Called now and then with (simulated time, duration); may be empty.
  std::function<void(double, double)> progress;
  const std::atomic<bool>* cancel = nullptr;
  double progressInterval = 2.0;  // wall seconds between progress calls
  // Statistics are taken after this time (skip the start-up transient).
  double statsFrom = 0.0;
  // Checkpoints: every checkpointEvery simulated seconds (rounded to whole steps) the whole run
  // state (the integrated state, the integrator's and the models' histories, the rows recorded
  // so far) is written to checkpointPath, atomically; resumeFrom continues a run from one, the
  // rows replayed to the recorder, so the record equals an uninterrupted run's bit for bit.
  // fingerprint (of the case as run: its bytes and overrides) is stored and checked on resume.
  // A model whose state cannot be saved (an FMU) makes either an InputError.
  double checkpointEvery = 0.0;
  std::string checkpointPath;
  std::string resumeFrom;
  std::string fingerprint;
};

struct RunSummary {
  StopReason reason = StopReason::kCompleted;
  std::string message;
  double simulatedTime = 0.0;
  double wallTime = 0.0;
  double realtimeFactor = 0.0;
  long steps = 0;
  double statsFrom = 0.0;                     // s, the statistics' window starts here
  std::map<std::string, ChannelStats> stats;  // per recorded column
  std::vector<std::string> columns;
};

// The columns every run records first.
std::vector<std::string> standardColumns();

class Run {
 public:
  explicit Run(const Case& c);
  Run(const Case& c, BuiltModel built);
  // Steps to the end of the case (or a stop), sending rows to the recorder.
  RunSummary execute(Recorder& recorder, const RunOptions& options = {});
  const BuiltModel& built() const { return m_built; }
  Simulator& simulator() { return *m_sim; }
  State& state() { return m_state; }
  const Case& spec() const { return m_case; }
  // The values of one recorded row at the current state.
  void currentRow(std::vector<double>& values);
  std::vector<std::string> columns() const;
  // The run state the scene draws beyond the integrated state (vortex-lattice wakes, the water
  // on deck), as numbers (empty when it draws none): a playback keeps it with each frame's
  // state and restores both, so every frame shows its own wakes.
  std::vector<double> drawnState() const;
  void restoreDrawnState(const std::vector<double>& numbers);
  // The body accelerations at the current state, from its derivative (one evaluation of the
  // model; kept for the recorded points and loads).
  const Vec6& accelerations();

 private:
  // Checkpoints (RunOptions): an InputError when a model cannot save its state; the file of
  // the run after `done` steps with the rows so far; the state restored from one (its rows out,
  // the steps done returned). A checkpoint of another case or a damaged one: InputError.
  void refuseCheckpointObstacles() const;
  void saveCheckpoint(const std::string& path, const std::string& fingerprint,
                      const std::vector<std::string>& columns, long done,
                      const std::vector<double>& rows);
  long loadCheckpoint(const std::string& path, const std::string& fingerprint,
                      const std::vector<std::string>& columns, std::vector<double>& rows);

  // The recorded points' columns at the current state (output.points): the acceleration from
  // the state's derivative, one more evaluation of the model per recorded row.
  void pointValues(const system::ShipKinematics& kin, std::vector<double>& values);

  Case m_case;
  BuiltModel m_built;
  std::unique_ptr<Simulator> m_sim;
  State m_state;
  Eigen::VectorXd m_xDot;  // the derivative at a recorded row (points, loads)
  Vec6 m_nuDot = Vec6::Zero();
  Eigen::VectorXd m_xAtDerivative;  // the state m_xDot was taken at, and its time
  double m_tAtDerivative = 0.0;
  const HullGirderLoads* m_loads = nullptr;  // the model's, when the case records loads
  std::size_t m_loadsSlot = 0;               // its place (its run state in m_state)
};

// Writes the summary JSON (keys documented in doc/cli.md).
// The FNV-1a 64-bit hash of a file's bytes, as 16 hex digits ("" when it cannot be read).
std::string fileHash(const std::string& path);

// A run's summary.json names its timeseries.csv (`timeseries`: file, bytes, FNV-1a hash) and
// is written after it: a summary whose hash does not match the CSV beside it belongs to
// another run (a kill between the two renames). Empty `timeseriesPath`: nothing named.
void writeSummaryJson(std::ostream& out, const Case& c, const BuiltModel& built,
                      const RunSummary& s, const std::string& timeseriesPath);
void writeSummaryJson(std::ostream& out, const Case& c, const BuiltModel& built,
                      const RunSummary& s);

}  // namespace seaway::build
