#pragma once
// Runs of a case in a worker thread with the core's run API: progress, cancel, the recorded
// rows delivered in batches to the GUI thread, and the result kept for plots, playback and
// export.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "seaway/build/run.h"
#include "seaway/scene/scene.h"

namespace seaway::studio {

// One finished (or cancelled, or failed) run.
struct RunResult {
  QString label;     // shown in the run list and the plot legends
  QString caseText;  // the case as run
  QString casePath;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // The integrated state at each recorded row (playback; not the whole State, whose models'
  // run state would cost every frame the radiation memory's history and the wakes).
  struct Frame {
    double t = 0.0;
    Eigen::VectorXd x;
  };
  std::vector<Frame> states;
  // With each frame, what the scene draws of the models' run state (wakes, water on deck;
  // empty when nothing of it is drawn).
  std::vector<std::vector<double>> drawnStates;
  build::RunSummary summary;
  std::shared_ptr<build::Run> run;  // the simulator at the end, for playback scenes
  QString error;                    // why it did not run (bad input), else empty
  bool cancelled = false;
  bool baseline = false;  // run by "Run baseline": the case with every stabiliser off

  // The column's index, or -1.
  int column(const std::string& name) const;
  // Puts the simulator at the end (run) back to recorded frame's state, the drawn model state
  // with it, for its scene. False when there is no such frame.
  bool restoreFrame(std::size_t frame) const;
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
QString stopText(const build::RunSummary& summary);

// Runs one case at a time in a worker thread (a std::thread, so that every hand-over between
// the threads goes through std::mutex and ThreadSanitizer sees it: Qt's own mutexes are futexes
// it cannot see). The worker puts what it has to say (columns, rows, progress, frames, log
// lines, the result) into a mailbox under the mutex and never calls Qt across threads; while a
// run goes on, a timer in the GUI thread empties the mailbox fifty times a second and emits the
// signals below, in the order the worker produced them. The signals are therefore always
// emitted in the controller's (GUI) thread. (Posting a queued call from the worker, as a first
// version did, hands Qt's event object between the threads through those futexes:
// ThreadSanitizer reported its delete as a race.)
class RunController : public QObject {
  Q_OBJECT

 public:
  explicit RunController(QObject* parent = nullptr);
  // Cancels a run in progress and waits for the worker to stop.
  ~RunController() override;

  bool busy() const { return m_busy; }
  // Starts a run of the case text (path for relative files); false when one is running.
  bool start(const QString& caseText, const QString& casePath, const QString& label);
  // Asks the running run to stop at its next step.
  void cancel();

  // Worker side (used by the worker's recorder): queues a message for the GUI thread.
  void post(std::function<void()> message);

 signals:
  void started(const QStringList& columns, double duration);
  void rows(const seaway::studio::RowBatch& batch);
  void progress(double t, double duration);
  // A few times a second: the scene of the present state, for the 3D view.
  void frame(const seaway::studio::LiveFramePtr& frame);
  void finished(const seaway::studio::RunResultPtr& result);
  void log(const QString& line);

 private:
  // GUI thread: emits what the worker queued.
  void drain();
  struct Request {
    QString caseText, casePath, label;
  };
  void workerLoop();
  void execute(const Request& request);

  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::optional<Request> m_request;             // the next run, under m_mutex
  bool m_quit = false;                          // under m_mutex
  std::deque<std::function<void()>> m_mailbox;  // under m_mutex
  QTimer m_poll;                                // GUI thread: empties the mailbox
  std::atomic<bool> m_cancel{false};
  bool m_busy = false;  // GUI thread only
  std::thread m_thread;
};

}  // namespace seaway::studio

Q_DECLARE_METATYPE(seaway::studio::RunResultPtr)
Q_DECLARE_METATYPE(seaway::studio::RowBatch)
Q_DECLARE_METATYPE(seaway::studio::LiveFramePtr)
