#include "run_worker.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSaveFile>
#include <exception>
#include <sstream>

#include "seaway/case/case.h"
#include "seaway/view/run_frames.h"

namespace seaway::studio {

bool RunResult::restoreFrame(std::size_t frame) const {
  if (!run || frame >= states.size())
    return false;
  run->state().t = states[frame].t;
  run->state().x = states[frame].x;
  if (frame < drawnStates.size())
    run->restoreDrawnState(drawnStates[frame]);
  return true;
}

int RunResult::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name)
      return static_cast<int>(i);
  }
  return -1;
}

bool RunResult::writeCsv(const QString& path, QString* why) const {
  // The command line's recorder writes the rows, through a temporary file.
  std::ostringstream text;
  build::CsvRecorder recorder(text);
  recorder.begin(columns);
  for (const auto& row : rows)
    recorder.row(row);
  recorder.end();
  QSaveFile file(path);
  const std::string bytes = text.str();
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(bytes.data(), static_cast<qint64>(bytes.size())) !=
          static_cast<qint64>(bytes.size()) ||
      !file.commit()) {
    if (why)
      *why = QCoreApplication::translate("RunResult", "cannot write %1: %2")
                 .arg(path, file.errorString());
    return false;
  }
  return true;
}

namespace {

// Keeps the rows and states and sends the new rows to the GUI thread every tenth of a second,
// and the scene of the present state four times a second (the 3D view follows the run).
class StreamingRecorder : public build::Recorder {
 public:
  StreamingRecorder(RunController* controller, RunResult* result, build::Run* run)
      : m_controller(controller), m_result(result), m_run(run) {
    m_clock.start();
  }
  void begin(const std::vector<std::string>& columns) override {
    m_result->columns = columns;
    QStringList names;
    for (const auto& c : columns)
      names << QString::fromStdString(c);
    const double duration = m_run->spec().simulation.duration;
    RunController* c = m_controller;
    m_controller->post([c, names, duration] { emit c->started(names, duration); });
    m_framer = std::make_unique<view::RunFramer>(*m_run);
    m_sceneClock.start();
  }
  void row(const std::vector<double>& values) override {
    m_result->rows.push_back(values);
    m_result->states.push_back({m_run->state().t, m_run->state().x});
    std::vector<double> drawn = m_run->drawnState();
    if (!drawn.empty())
      m_result->drawnStates.push_back(std::move(drawn));
    m_pending.push_back(QVector<double>(values.begin(), values.end()));
    if (m_clock.elapsed() > 100)
      flush();
    if (m_framer && m_sceneClock.elapsed() > 250) {
      auto f = std::make_shared<LiveFrame>();
      f->scene = m_framer->frame(*m_run);
      f->eta = m_run->state().eta();
      RunController* c = m_controller;
      LiveFramePtr shown = std::move(f);
      m_controller->post([c, shown] { emit c->frame(shown); });
      m_sceneClock.restart();
    }
  }
  void end() override { flush(); }
  void flush() {
    if (!m_pending.isEmpty()) {
      RunController* c = m_controller;
      m_controller->post([c, batch = std::move(m_pending)] { emit c->rows(batch); });
    }
    m_pending = RowBatch();
    m_clock.restart();
  }

 private:
  RunController* m_controller;
  RunResult* m_result;
  build::Run* m_run;
  RowBatch m_pending;
  QElapsedTimer m_clock;
  std::unique_ptr<view::RunFramer> m_framer;
  QElapsedTimer m_sceneClock;
};

}  // namespace

QString stopText(const build::RunSummary& s) {
  // The reason in the interface language; the core's own words (which say where and why a run
  // stopped early) follow in parentheses.
  switch (s.reason) {
    case dynamics::StopReason::kCompleted:
      return RunController::tr("completed");
    case dynamics::StopReason::kCancelled:
      return RunController::tr("cancelled");
    case dynamics::StopReason::kCapsized:
      return RunController::tr("capsized (%1)").arg(QString::fromStdString(s.message));
    case dynamics::StopReason::kDiverged:
      return RunController::tr("the integration diverged (%1)")
          .arg(QString::fromStdString(s.message));
    case dynamics::StopReason::kFailed:
      return RunController::tr("a model stopped the run (%1)")
          .arg(QString::fromStdString(s.message));
  }
  return QString::fromStdString(s.message);
}

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RunResultPtr>();
  qRegisterMetaType<RowBatch>();
  qRegisterMetaType<LiveFramePtr>();
  m_poll.setInterval(20);
  connect(&m_poll, &QTimer::timeout, this, &RunController::drain);
  m_thread = std::thread([this] { workerLoop(); });
}

RunController::~RunController() {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_quit = true;
  }
  m_cancel = true;
  m_wake.notify_all();
  m_thread.join();
  // Messages still in the mailbox are dropped with it: nobody is left to receive them.
}

bool RunController::start(const QString& caseText, const QString& casePath, const QString& label) {
  if (m_busy)
    return false;
  m_busy = true;
  m_cancel = false;
  m_poll.start();
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_request = Request{caseText, casePath, label};
  }
  m_wake.notify_all();
  return true;
}

void RunController::cancel() {
  m_cancel = true;
}

void RunController::post(std::function<void()> message) {
  std::lock_guard<std::mutex> lock(m_mutex);
  m_mailbox.push_back(std::move(message));
}

void RunController::drain() {
  std::deque<std::function<void()>> messages;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    messages.swap(m_mailbox);
  }
  for (auto& m : messages)
    m();
  // The last message of a run (finished) cleared m_busy: nothing more will come.
  if (!m_busy)
    m_poll.stop();
}

void RunController::workerLoop() {
  for (;;) {
    Request request;
    {
      std::unique_lock<std::mutex> lock(m_mutex);
      m_wake.wait(lock, [this] { return m_quit || m_request.has_value(); });
      if (m_quit)
        return;
      request = std::move(*m_request);
      m_request.reset();
    }
    execute(request);
  }
}

void RunController::execute(const Request& request) {
  auto result = std::make_shared<RunResult>();
  result->label = request.label;
  result->caseText = request.caseText;
  result->casePath = request.casePath;
  auto say = [this](const QString& line) { post([this, line] { emit log(line); }); };
  try {
    const Case c = parseCase(request.caseText.toStdString(), request.casePath.toStdString());
    say(tr("Building the model of %1").arg(QString::fromStdString(c.name)));
    result->run = std::make_shared<build::Run>(c);
    StreamingRecorder recorder(this, result.get(), result->run.get());
    build::RunOptions options;
    options.cancel = &m_cancel;
    options.progressInterval = 0.1;
    options.progress = [this](double t, double duration) {
      post([this, t, duration] { emit progress(t, duration); });
    };
    say(tr("Running %1: %2 s of simulated time")
            .arg(QString::fromStdString(c.name))
            .arg(c.simulation.duration));
    result->summary = result->run->execute(recorder, options);
    result->cancelled = result->summary.reason == dynamics::StopReason::kCancelled;
    say(tr("%1: %2, %3 s simulated in %4 s (%5x real time)")
            .arg(QString::fromStdString(c.name), stopText(result->summary))
            .arg(result->summary.simulatedTime, 0, 'f', 1)
            .arg(result->summary.wallTime, 0, 'f', 1)
            .arg(result->summary.realtimeFactor, 0, 'f', 1));
  } catch (const std::exception& e) {
    result->error = QString::fromStdString(e.what());
    say(tr("The run failed: %1").arg(result->error));
  }
  // The worker keeps no reference to the result once it is handed over.
  post([this, r = std::move(result)] {
    m_busy = false;
    emit finished(r);
  });
}

}  // namespace seaway::studio
