// The GUI's job runner on its own: a job's Finish runs on the GUI thread, a
// failure delivers the exception's message, cancel stops a running job (its
// Finish never runs), a newer job supersedes an older one, the step text
// arrives, and progress is throttled: 100,000 setProgress calls give a
// handful of signals, not 100,000 queued events.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <memory>
#include <new>

#include "algorithms/core/error.h"
#include "widgets/job_runner.h"

namespace {

constexpr int kTimeoutMs = 20000;

}  // namespace

class JobRunnerTest : public QObject {
  Q_OBJECT

 private slots:
  void finishRunsOnTheGuiThread() {
    wb::JobRunner runner;
    QSignalSpy finished(&runner, &wb::JobRunner::finished);
    QSignalSpy failed(&runner, &wb::JobRunner::failed);
    QSignalSpy busy(&runner, &wb::JobRunner::busyChanged);
    QThread* gui = QThread::currentThread();
    auto workerThread = std::make_shared<QThread*>(nullptr);
    QThread* finishThread = nullptr;
    runner.start(QStringLiteral("sum"), [&, workerThread](wb::Progress&) -> wb::JobRunner::Finish {
      *workerThread = QThread::currentThread();
      return [&] { finishThread = QThread::currentThread(); };
    });
    QVERIFY(runner.isBusy());
    QCOMPARE(runner.what(), QStringLiteral("sum"));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kTimeoutMs);
    QCOMPARE(failed.count(), 0);
    QVERIFY(!runner.isBusy());
    QVERIFY(*workerThread != gui);
    QCOMPARE(finishThread, gui);
    QCOMPARE(busy.count(), 2);
    QCOMPARE(busy.at(0).at(0).toBool(), true);
    QCOMPARE(busy.at(1).at(0).toBool(), false);
  }

  void failureDeliversTheMessage() {
    wb::JobRunner runner;
    QSignalSpy failed(&runner, &wb::JobRunner::failed);
    QSignalSpy finished(&runner, &wb::JobRunner::finished);
    runner.start(QStringLiteral("read"),
                 [](wb::Progress&) -> wb::JobRunner::Finish { wb::throwInput("scan.pcd", "line 3: not a number"); });
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kTimeoutMs);
    QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("scan.pcd: line 3: not a number"));
    QCOMPARE(finished.count(), 0);

    runner.start(QStringLiteral("big.pcd"), [](wb::Progress&) -> wb::JobRunner::Finish { throw std::bad_alloc(); });
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 2, kTimeoutMs);
    QCOMPARE(failed.at(1).at(0).toString(), QStringLiteral("big.pcd: not enough memory"));
  }

  void cancelStopsARunningJob() {
    wb::JobRunner runner;
    QSignalSpy cancelled(&runner, &wb::JobRunner::cancelled);
    QSignalSpy finished(&runner, &wb::JobRunner::finished);
    auto running = std::make_shared<std::atomic<bool>>(false);
    bool finishRan = false;
    runner.start(QStringLiteral("forever"), [running, &finishRan](wb::Progress& progress) -> wb::JobRunner::Finish {
      running->store(true);
      for (;;) {
        progress.checkCancelled();
        QThread::msleep(1);
      }
      return [&finishRan] { finishRan = true; };
    });
    // The event loop runs while the job does.
    QTRY_VERIFY_WITH_TIMEOUT(running->load(), kTimeoutMs);
    QVERIFY(runner.isBusy());
    runner.cancel();
    QVERIFY(runner.isCancelling());
    QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, kTimeoutMs);
    QCOMPARE(finished.count(), 0);
    QVERIFY(!finishRan);
    QVERIFY(!runner.isBusy());
  }

  void aNewerJobSupersedesTheRunningOne() {
    wb::JobRunner runner;
    QSignalSpy finished(&runner, &wb::JobRunner::finished);
    QSignalSpy cancelled(&runner, &wb::JobRunner::cancelled);
    auto running = std::make_shared<std::atomic<bool>>(false);
    int ran = 0;
    runner.start(QStringLiteral("old"), [running, &ran](wb::Progress& progress) -> wb::JobRunner::Finish {
      running->store(true);
      for (;;) {
        progress.checkCancelled();
        QThread::msleep(1);
      }
      return [&ran] { ran = 1; };
    });
    QTRY_VERIFY_WITH_TIMEOUT(running->load(), kTimeoutMs);
    runner.start(QStringLiteral("new"), [&ran](wb::Progress&) -> wb::JobRunner::Finish { return [&ran] { ran = 2; }; });
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kTimeoutMs);
    runner.cancelAndWait();  // the old one has wound down
    QCoreApplication::processEvents();
    QCOMPARE(ran, 2);
    QCOMPARE(cancelled.count(), 0);  // the old job's end is dropped, not reported
    QCOMPARE(finished.count(), 1);
  }

  void progressIsThrottled() {
    wb::JobRunner runner;
    QSignalSpy progress(&runner, &wb::JobRunner::progressChanged);
    QSignalSpy steps(&runner, &wb::JobRunner::stepChanged);
    QSignalSpy finished(&runner, &wb::JobRunner::finished);
    constexpr int kCalls = 100000;
    runner.start(QStringLiteral("count"), [](wb::Progress& p) -> wb::JobRunner::Finish {
      p.setStep("counting");
      for (int i = 1; i <= kCalls; ++i) p.setProgress(double(i) / kCalls);
      return nullptr;
    });
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kTimeoutMs);
    // The 0 at the start, at most one a frame, and the last value the job reported.
    QVERIFY2(progress.count() >= 2 && progress.count() <= 40, qPrintable(QString::number(progress.count())));
    QCOMPARE(progress.first().at(0).toInt(), 0);
    QCOMPARE(progress.last().at(0).toInt(), 1000);
    // The step the job named (started() carries the job's name).
    QCOMPARE(steps.count(), 1);
    QCOMPARE(steps.first().at(0).toString(), QStringLiteral("counting"));
  }

  void destroyingTheRunnerWaitsForItsJob() {
    auto done = std::make_shared<std::atomic<bool>>(false);
    auto running = std::make_shared<std::atomic<bool>>(false);
    {
      wb::JobRunner runner;
      runner.start(QStringLiteral("slow"), [done, running](wb::Progress& progress) -> wb::JobRunner::Finish {
        running->store(true);
        try {
          for (;;) {
            progress.checkCancelled();
            QThread::msleep(1);
          }
        } catch (const wb::Cancelled&) {
          done->store(true);
          throw;
        }
      });
      QTRY_VERIFY_WITH_TIMEOUT(running->load(), kTimeoutMs);
    }
    QVERIFY(done->load());  // cancelled and wound down before the destructor returned
  }
};

QTEST_GUILESS_MAIN(JobRunnerTest)
#include "test_job_runner.moc"
