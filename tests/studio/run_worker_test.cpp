// The studio's run worker without the window: a run of a sample case in the worker thread
// delivers every recorded row to the GUI thread, in order, with progress, live frames and the
// result; Cancel stops it; a second run waits for the first; a bad case is an error, not a
// crash; the controller can be destroyed in the middle of a run. Only Qt Core is needed, so
// the ThreadSanitizer build (bash packaging/bootstrap.sh tsan) runs this program as the race
// check of the studio's worker thread. (GoogleTest rather than QtTest: QtTest's watchdog thread
// synchronises through Qt's futexes, which ThreadSanitizer cannot see, and is reported.)

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QThread>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "run_worker.h"
#include "seaway/view/run_scene.h"

using seaway::studio::LiveFramePtr;
using seaway::studio::RowBatch;
using seaway::studio::RunController;
using seaway::studio::RunResultPtr;

namespace {

const QString kCasePath =
    QStringLiteral(SEAWAY_SOURCE_DIR "/resources/cases/stabilisers_s175_fins.yaml");

// The fins sample with a coarser hull and the given duration.
QString finsCase(const QString& duration) {
  QFile f(kCasePath);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  QString text = QString::fromUtf8(f.readAll());
  text.replace(QStringLiteral("panels: 2000"), QStringLiteral("panels: 300"));
  text.replace(QStringLiteral("duration: 500 s"), QStringLiteral("duration: ") + duration);
  return text;
}

// What the GUI thread saw of one run.
struct Seen {
  QStringList columns;
  double duration = 0.0;
  std::vector<QVector<double>> rows;
  std::vector<double> progress;
  int frames = 0;
  QStringList log;
  RunResultPtr result;
  bool offThread = false;  // a signal arrived outside the GUI thread
};

void watch(RunController& c, Seen& seen) {
  QThread* gui = QThread::currentThread();
  auto check = [&seen, gui] {
    if (QThread::currentThread() != gui)
      seen.offThread = true;
  };
  QObject::connect(&c, &RunController::started, &c,
                   [&seen, check](const QStringList& cols, double d) {
                     check();
                     seen.columns = cols;
                     seen.duration = d;
                   });
  QObject::connect(&c, &RunController::rows, &c, [&seen, check](const RowBatch& b) {
    check();
    for (const auto& r : b)
      seen.rows.push_back(r);
  });
  QObject::connect(&c, &RunController::progress, &c, [&seen, check](double t, double) {
    check();
    seen.progress.push_back(t);
  });
  QObject::connect(&c, &RunController::frame, &c, [&seen, check](const LiveFramePtr& f) {
    check();
    if (f && !f->scene.meshes.empty())
      ++seen.frames;
  });
  QObject::connect(&c, &RunController::log, &c, [&seen, check](const QString& line) {
    check();
    seen.log << line;
  });
  QObject::connect(&c, &RunController::finished, &c, [&seen, check](const RunResultPtr& r) {
    check();
    seen.result = r;
  });
}

// Lets the GUI thread's event loop run until done() or the time is up.
template <class Done>
bool waitFor(Done done, int ms = 600000) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > ms)
      return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace

TEST(StudioRunWorker, DeliversEveryRowInOrderToTheGuiThread) {
  const QString text = finsCase(QStringLiteral("1500 s"));
  ASSERT_FALSE(text.isEmpty());
  RunController c;
  Seen seen;
  watch(c, seen);
  ASSERT_TRUE(c.start(text, kCasePath, QStringLiteral("fins")));
  EXPECT_TRUE(c.busy());
  // A second run is refused while the first one runs.
  EXPECT_FALSE(c.start(text, kCasePath, QStringLiteral("again")));
  ASSERT_TRUE(waitFor([&] { return seen.result != nullptr; }, 600000));
  EXPECT_FALSE(c.busy());
  EXPECT_FALSE(seen.offThread);
  const RunResultPtr r = seen.result;
  ASSERT_TRUE(r->error.isEmpty()) << r->error.toStdString();
  EXPECT_FALSE(r->cancelled);
  EXPECT_EQ(r->summary.reason, seaway::dynamics::StopReason::kCompleted);
  EXPECT_EQ(seen.duration, 1500.0);
  EXPECT_EQ(static_cast<std::size_t>(seen.columns.size()), r->columns.size());
  // Every row the recorder kept reached the GUI thread, once and in order.
  EXPECT_GT(r->rows.size(), 100u);
  EXPECT_EQ(seen.rows.size(), r->rows.size());
  EXPECT_EQ(r->states.size(), r->rows.size());
  for (std::size_t i = 0; i < r->rows.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(seen.rows[i].size()), r->rows[i].size());
    for (int k = 0; k < seen.rows[i].size(); ++k)
      EXPECT_EQ(seen.rows[i][k], r->rows[i][static_cast<std::size_t>(k)]);
  }
  const int time = r->column("time_s");
  EXPECT_TRUE(time >= 0);
  EXPECT_TRUE(std::abs(r->rows.back()[static_cast<std::size_t>(time)] - 1500.0) < 1e-6);
  EXPECT_FALSE(seen.progress.empty());
  for (std::size_t i = 1; i < seen.progress.size(); ++i)
    EXPECT_TRUE(seen.progress[i] >= seen.progress[i - 1]);
  EXPECT_TRUE(seen.log.size() >= 3);
  // The simulator at the end is handed over for playback scenes.
  EXPECT_TRUE(r->run != nullptr);
  EXPECT_TRUE(std::abs(r->run->state().t - 1500.0) < 1e-6);
  EXPECT_GT(seen.frames, 0);
}

TEST(StudioRunWorker, CancelStopsTheRunAndTheNextRunStarts) {
  RunController c;
  Seen seen;
  watch(c, seen);
  EXPECT_TRUE(c.start(finsCase(QStringLiteral("100000 s")), kCasePath, QStringLiteral("long")));
  ASSERT_TRUE(waitFor([&] { return seen.rows.size() > 20; }, 600000));
  c.cancel();
  ASSERT_TRUE(waitFor([&] { return seen.result != nullptr; }, 600000));
  EXPECT_TRUE(seen.result->cancelled);
  EXPECT_EQ(seen.result->summary.reason, seaway::dynamics::StopReason::kCancelled);
  EXPECT_TRUE(seen.result->summary.simulatedTime < 100000.0);
  EXPECT_EQ(seen.rows.size(), seen.result->rows.size());

  // The same controller runs the next case to its end.
  Seen next;
  watch(c, next);
  EXPECT_TRUE(c.start(finsCase(QStringLiteral("10 s")), kCasePath, QStringLiteral("short")));
  ASSERT_TRUE(waitFor([&] { return next.result != nullptr; }, 600000));
  EXPECT_EQ(next.result->summary.reason, seaway::dynamics::StopReason::kCompleted);
  EXPECT_TRUE(!next.offThread && !seen.offThread);
}

TEST(StudioRunWorker, ABadCaseIsAnErrorNotACrash) {
  RunController c;
  Seen seen;
  watch(c, seen);
  ASSERT_TRUE(c.start(QStringLiteral("ship: {hull: {generate: \"box:10,4,abc,6\"}}\n"), QString(),
                      QStringLiteral("bad")));
  ASSERT_TRUE(waitFor([&] { return seen.result != nullptr; }, 60000));
  EXPECT_FALSE(seen.result->error.isEmpty());
  EXPECT_TRUE(seen.result->rows.empty());
  EXPECT_FALSE(c.busy());
}

TEST(StudioRunWorker, TheControllerCanBeDestroyedDuringARun) {
  auto c = std::make_unique<RunController>();
  Seen seen;
  watch(*c, seen);
  EXPECT_TRUE(c->start(finsCase(QStringLiteral("100000 s")), kCasePath, QStringLiteral("long")));
  ASSERT_TRUE(waitFor([&] { return seen.rows.size() > 5; }, 600000));
  c.reset();  // cancels, joins the worker; queued messages are dropped with it
  QCoreApplication::processEvents();
  EXPECT_TRUE(seen.result == nullptr);
}

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// Playback restores each frame's whole state: with vortex-lattice fins, two frames of one run
// show different wakes (not the wakes at the end of the run in every frame), and a frame shown
// again shows the same wake as the first time.
TEST(StudioRunWorker, PlaybackShowsEachFramesOwnWakes) {
  QString text = finsCase(QStringLiteral("60 s"));
  ASSERT_FALSE(text.isEmpty());
  text.replace(QStringLiteral("mode: fixed_fins"), QStringLiteral("mode: active_fins"));
  text.replace(QStringLiteral("lift: {model: low-aspect-ratio, stall_angle: 25 deg, "
                              "cross_flow_drag: 0.9}"),
               QStringLiteral("lift: {model: vortex-lattice}"));
  ASSERT_TRUE(text.contains(QStringLiteral("vortex-lattice")));
  RunController c;
  Seen seen;
  watch(c, seen);
  ASSERT_TRUE(c.start(text, kCasePath, QStringLiteral("wakes")));
  ASSERT_TRUE(waitFor([&] { return seen.result != nullptr; }, 600000));
  const RunResultPtr r = seen.result;
  ASSERT_TRUE(r->error.isEmpty()) << r->error.toStdString();
  ASSERT_EQ(r->drawnStates.size(), r->states.size());
  // A digest of the wakes' circulations drawn at a frame (not their vertices: the pose alone
  // moves those).
  const auto digestOf = [](const seaway::scene::Scene& s) {
    double digest = 0.0;
    int found = 0;
    for (const auto& m : s.meshes) {
      if (m.name.find("_wake") == std::string::npos)
        continue;
      ++found;
      double k = 1.0;
      for (const double x : m.scalar.values)
        digest += (k += 1.0) * x;
    }
    EXPECT_EQ(found, 2);  // the mirrored pair
    return digest;
  };
  const auto wakes = [&](std::size_t frame) {
    EXPECT_TRUE(r->restoreFrame(frame));
    return digestOf(seaway::view::sceneOfRun(*r->run));
  };
  const std::size_t a = r->states.size() / 3, b = 2 * r->states.size() / 3;
  const double wakeA = wakes(a);
  const double wakeB = wakes(b);
  EXPECT_NE(wakeA, wakeB);
  EXPECT_EQ(wakes(a), wakeA);
  // The integrated state alone would leave the last restored wakes in both frames.
  r->run->state().t = r->states[b].t;
  r->run->state().x = r->states[b].x;
  EXPECT_EQ(digestOf(seaway::view::sceneOfRun(*r->run)), wakeA);
}
