#include "widgets/job_runner.h"

#include <QThread>
#include <QThreadPool>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <new>

namespace wb {

// A job's progress as the worker reports it: stores only; the runner's frame
// timer reads them on the GUI thread.
class JobRunner::Job : public Progress {
 public:
  void setProgress(double fraction) override {
    const int permille = fraction > 0 ? (fraction < 1 ? static_cast<int>(std::lround(fraction * 1000)) : 1000) : 0;
    permille_.store(permille, std::memory_order_relaxed);
  }
  void setStep(const std::string& what) override {
    std::lock_guard<std::mutex> lock(mutex_);
    step_ = QString::fromStdString(what);
    stepVersion_.fetch_add(1, std::memory_order_release);
  }
  bool isCancelled() const override { return cancelled_.load(); }
  void cancel() { cancelled_.store(true); }

  int permille() const { return permille_.load(std::memory_order_relaxed); }
  unsigned stepVersion() const { return stepVersion_.load(std::memory_order_acquire); }
  QString step() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return step_;
  }

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<int> permille_{0};
  std::atomic<unsigned> stepVersion_{0};
  mutable std::mutex mutex_;
  QString step_;
};

struct JobRunner::Tracker {
  std::mutex mutex;
  std::condition_variable idle;
  int running = 0;
};

QThreadPool& JobRunner::pool() {
  // Enough threads that a job of one page never waits for another page's, and
  // a cancelled job can wind down beside the one that replaced it.
  static QThreadPool pool;
  static const bool sized = (pool.setMaxThreadCount(std::max(8, QThread::idealThreadCount())), true);
  (void)sized;
  return pool;
}

JobRunner::JobRunner(QObject* parent) : QObject(parent), tracker_(std::make_shared<Tracker>()) {
  frameTimer_.setInterval(kFrameMs);
  connect(&frameTimer_, &QTimer::timeout, this, &JobRunner::poll);
}

JobRunner::~JobRunner() { cancelAndWait(); }

bool JobRunner::isCancelling() const { return current_ && current_->isCancelled(); }

void JobRunner::cancel() {
  if (current_) current_->cancel();
}

void JobRunner::cancelAndWait() {
  cancel();
  std::unique_lock<std::mutex> lock(tracker_->mutex);
  tracker_->idle.wait(lock, [this] { return tracker_->running == 0; });
}

void JobRunner::start(const QString& what, Work work) {
  if (current_) current_->cancel();  // superseded: its outcome is dropped
  auto job = std::make_shared<Job>();
  const bool wasBusy = current_ != nullptr;
  current_ = job;
  what_ = what;
  shownPermille_ = 0;
  shownStep_ = 0;
  {
    std::lock_guard<std::mutex> lock(tracker_->mutex);
    ++tracker_->running;
  }
  if (!wasBusy) emit busyChanged(true);
  emit started(what);
  emit progressChanged(0);
  frameTimer_.start();

  std::shared_ptr<Tracker> tracker = tracker_;
  pool().start([this, job, tracker, what, work = std::move(work)]() mutable {
    Finish finish;
    QString message;
    Outcome outcome = Outcome::Done;
    try {
      job->checkCancelled();  // cancelled while it waited for a thread
      finish = work(*job);
    } catch (const Cancelled&) {
      outcome = Outcome::Cancelled;
    } catch (const std::bad_alloc&) {
      outcome = Outcome::Failed;
      message = what + QStringLiteral(": not enough memory");
    } catch (const std::exception& e) {
      outcome = Outcome::Failed;
      message = QString::fromStdString(e.what());
    }
    // The runner outlives this post (its destructor waits below); a post to a
    // runner deleted since is dropped by Qt.
    QMetaObject::invokeMethod(
        this, [this, job, outcome, finish, message] { end(job, outcome, finish, message); }, Qt::QueuedConnection);
    // The closures may hold the last references to the owner's data: gone before the owner may go.
    finish = nullptr;
    work = nullptr;
    std::lock_guard<std::mutex> lock(tracker->mutex);
    if (--tracker->running == 0) tracker->idle.notify_all();
  });
}

void JobRunner::poll() {
  if (!current_) return;
  const int permille = current_->permille();
  if (permille != shownPermille_) {
    shownPermille_ = permille;
    emit progressChanged(permille);
  }
  const unsigned version = current_->stepVersion();
  if (version != shownStep_) {
    shownStep_ = version;
    emit stepChanged(current_->step());
  }
}

void JobRunner::end(const std::shared_ptr<Job>& job, Outcome outcome, const Finish& finish, const QString& message) {
  if (job != current_) return;  // superseded by a newer job
  poll();                       // the last progress the job reported
  current_.reset();
  frameTimer_.stop();
  emit busyChanged(false);
  switch (outcome) {
    case Outcome::Done:
      if (finish) finish();
      emit finished();
      break;
    case Outcome::Failed:
      emit failed(message);
      break;
    case Outcome::Cancelled:
      emit cancelled();
      break;
  }
}

}  // namespace wb
