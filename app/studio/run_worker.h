#pragma once
// Runs of a case in a worker thread with the core's run API: progress, cancel, the recorded
// rows delivered in batches to the GUI thread by queued signals, and the result kept for
// plots, playback and export.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QThread>
#include <QVector>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "seaway/dynamics/run.h"
#include "seaway/scene/scene.h"

namespace seaway::studio {

// One finished (or cancelled, or failed) run.
struct RunResult {
  QString label;     // shown in the run list and the plot legends
  QString caseText;  // the case as run
  QString casePath;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<dynamics::State> states;  // the state at each recorded row (playback)
  dynamics::RunSummary summary;
  std::shared_ptr<dynamics::Run> run;  // the simulator at the end, for playback scenes
  QString error;                       // why it did not run (bad input), else empty
  bool cancelled = false;
  bool baseline = false;  // run by "Run baseline": the case with every stabiliser off

  // The column's index, or -1.
  int column(const std::string& name) const;
  // Writes the rows as the command line's timeseries.csv. False when it cannot be written.
  bool writeCsv(const QString& path, QString* why) const;
};

using RunResultPtr = std::shared_ptr<RunResult>;

// A picture of a run in progress: its scene (framed as the playback frames it) and the pose.
struct LiveFrame {
  scene::Scene scene;
  Vec6 eta = Vec6::Zero();
};
using LiveFramePtr = std::shared_ptr<const LiveFrame>;
using RowBatch = QVector<QVector<double>>;

// How a run ended, in the interface language.
QString stopText(const dynamics::RunSummary& summary);

// Lives in the worker thread; started through RunController.
class RunWorker : public QObject {
  Q_OBJECT

 public:
  explicit RunWorker(std::atomic<bool>* cancel) : m_cancel(cancel) {}

 public slots:
  void execute(const QString& caseText, const QString& casePath, const QString& label);

 signals:
  void started(const QStringList& columns, double duration);
  void rows(const seaway::studio::RowBatch& batch);
  void progress(double t, double duration);
  // A few times a second: the scene of the present state, for the 3D view.
  void frame(const seaway::studio::LiveFramePtr& frame);
  void finished(const seaway::studio::RunResultPtr& result);
  void log(const QString& line);

 private:
  std::atomic<bool>* m_cancel;
};

// Owns the worker thread; one run at a time.
class RunController : public QObject {
  Q_OBJECT

 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  bool busy() const { return m_busy; }
  // Starts a run of the case text (path for relative files); false when one is running.
  bool start(const QString& caseText, const QString& casePath, const QString& label);
  // Asks the running run to stop at its next step.
  void cancel();

 signals:
  void started(const QStringList& columns, double duration);
  void rows(const seaway::studio::RowBatch& batch);
  void progress(double t, double duration);
  void frame(const seaway::studio::LiveFramePtr& frame);
  void finished(const seaway::studio::RunResultPtr& result);
  void log(const QString& line);
  void requestRun(const QString& caseText, const QString& casePath, const QString& label);

 private:
  QThread m_thread;
  std::atomic<bool> m_cancel{false};
  bool m_busy = false;
};

}  // namespace seaway::studio

Q_DECLARE_METATYPE(seaway::studio::RunResultPtr)
Q_DECLARE_METATYPE(seaway::studio::RowBatch)
Q_DECLARE_METATYPE(seaway::studio::LiveFramePtr)
