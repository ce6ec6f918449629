#include "run_worker.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSaveFile>
#include <exception>
#include <sstream>

#include "seaway/case/case.h"
#include "seaway/scene/run_frames.h"

namespace seaway::studio {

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
  dynamics::CsvRecorder recorder(text);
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
class StreamingRecorder : public dynamics::Recorder {
 public:
  StreamingRecorder(RunWorker* worker, RunResult* result, dynamics::Run* run)
      : m_worker(worker), m_result(result), m_run(run) {
    m_clock.start();
  }
  void begin(const std::vector<std::string>& columns) override {
    m_result->columns = columns;
    QStringList names;
    for (const auto& c : columns)
      names << QString::fromStdString(c);
    emit m_worker->started(names, m_run->spec().simulation.duration);
    m_framer = std::make_unique<scene::RunFramer>(*m_run);
    m_sceneClock.start();
  }
  void row(const std::vector<double>& values) override {
    m_result->rows.push_back(values);
    m_result->states.push_back(m_run->state());
    m_pending.push_back(QVector<double>(values.begin(), values.end()));
    if (m_clock.elapsed() > 100)
      flush();
    if (m_framer && m_sceneClock.elapsed() > 250) {
      auto f = std::make_shared<LiveFrame>();
      f->scene = m_framer->frame(*m_run);
      f->eta = m_run->state().eta();
      emit m_worker->frame(f);
      m_sceneClock.restart();
    }
  }
  void end() override { flush(); }
  void flush() {
    if (!m_pending.isEmpty())
      emit m_worker->rows(m_pending);
    m_pending.clear();
    m_clock.restart();
  }

 private:
  RunWorker* m_worker;
  RunResult* m_result;
  dynamics::Run* m_run;
  RowBatch m_pending;
  QElapsedTimer m_clock;
  std::unique_ptr<scene::RunFramer> m_framer;
  QElapsedTimer m_sceneClock;
};

}  // namespace

QString stopText(const dynamics::RunSummary& s) {
  // The reason in the interface language; the core's own words (which say where and why a run
  // stopped early) follow in parentheses.
  switch (s.reason) {
    case dynamics::StopReason::kCompleted:
      return RunWorker::tr("completed");
    case dynamics::StopReason::kCancelled:
      return RunWorker::tr("cancelled");
    case dynamics::StopReason::kCapsized:
      return RunWorker::tr("capsized (%1)").arg(QString::fromStdString(s.message));
    case dynamics::StopReason::kDiverged:
      return RunWorker::tr("the integration diverged (%1)").arg(QString::fromStdString(s.message));
  }
  return QString::fromStdString(s.message);
}

void RunWorker::execute(const QString& caseText, const QString& casePath, const QString& label) {
  auto result = std::make_shared<RunResult>();
  result->label = label;
  result->caseText = caseText;
  result->casePath = casePath;
  try {
    const Case c = parseCase(caseText.toStdString(), casePath.toStdString());
    emit log(tr("Building the model of %1").arg(QString::fromStdString(c.name)));
    result->run = std::make_shared<dynamics::Run>(c);
    StreamingRecorder recorder(this, result.get(), result->run.get());
    dynamics::RunOptions options;
    options.cancel = m_cancel;
    options.progressInterval = 0.1;
    options.progress = [this](double t, double duration) { emit progress(t, duration); };
    emit log(tr("Running %1: %2 s of simulated time")
                 .arg(QString::fromStdString(c.name))
                 .arg(c.simulation.duration));
    result->summary = result->run->execute(recorder, options);
    result->cancelled = result->summary.reason == dynamics::StopReason::kCancelled;
    emit log(tr("%1: %2, %3 s simulated in %4 s (%5x real time)")
                 .arg(QString::fromStdString(c.name), stopText(result->summary))
                 .arg(result->summary.simulatedTime, 0, 'f', 1)
                 .arg(result->summary.wallTime, 0, 'f', 1)
                 .arg(result->summary.realtimeFactor, 0, 'f', 1));
  } catch (const std::exception& e) {
    result->error = QString::fromStdString(e.what());
    emit log(tr("The run failed: %1").arg(result->error));
  }
  emit finished(result);
}

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RunResultPtr>();
  qRegisterMetaType<RowBatch>();
  qRegisterMetaType<LiveFramePtr>();
  auto* worker = new RunWorker(&m_cancel);
  worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, worker, &QObject::deleteLater);
  connect(this, &RunController::requestRun, worker, &RunWorker::execute);
  connect(worker, &RunWorker::started, this, &RunController::started);
  connect(worker, &RunWorker::rows, this, &RunController::rows);
  connect(worker, &RunWorker::progress, this, &RunController::progress);
  connect(worker, &RunWorker::frame, this, &RunController::frame);
  connect(worker, &RunWorker::log, this, &RunController::log);
  connect(worker, &RunWorker::finished, this, [this](const RunResultPtr& r) {
    m_busy = false;
    emit finished(r);
  });
  m_thread.setObjectName(QStringLiteral("seaway-run"));
  m_thread.start();
}

RunController::~RunController() {
  m_cancel = true;
  m_thread.quit();
  m_thread.wait();
}

bool RunController::start(const QString& caseText, const QString& casePath, const QString& label) {
  if (m_busy)
    return false;
  m_busy = true;
  m_cancel = false;
  emit requestRun(caseText, casePath, label);
  return true;
}

void RunController::cancel() {
  m_cancel = true;
}

}  // namespace seaway::studio
