#pragma once
// The GUI's one way to run work off the GUI thread (issue 13, item 4): every
// page, the cloud loader, the session manager and the workbench's preview
// start their jobs here, and all of them run on one thread pool.
//
// A job is a function run on a worker thread with a wb::Progress; it returns
// what to do on the GUI thread when it has succeeded (a closure, possibly
// empty). Its progress and step text reach the GUI thread at most once a frame
// (a timer polls the job's atomics, so a stage that reports every point costs
// a store, not an event); cancel() sets the flag Progress::checkCancelled
// reads; the job ends with finished, failed (the exception's message) or
// cancelled. One job at a time is current: starting another cancels the
// current one, whose outcome is then dropped (it may still wind down on a
// worker thread beside the new one).
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>

#include "algorithms/core/progress.h"

class QThreadPool;

namespace wb {

class JobRunner : public QObject {
  Q_OBJECT

 public:
  // Run on the GUI thread after the job has succeeded.
  using Finish = std::function<void()>;
  // Run on a worker thread; throws Cancelled (Progress::checkCancelled) or any exception.
  using Work = std::function<Finish(Progress& progress)>;
  // The interval at which progress and step text are passed on (60 frames a second).
  static constexpr int kFrameMs = 16;

  explicit JobRunner(QObject* parent = nullptr);
  // Cancels this runner's jobs and waits for them (they may use what the owner holds).
  ~JobRunner() override;

  // Starts `work`; `what` names the job (started(what), messages); the job's
  // Progress::setStep texts follow as stepChanged.
  void start(const QString& what, Work work);
  // Asks the current job to stop at its next checkCancelled; cancelled() follows.
  void cancel();
  // Cancels and waits until none of this runner's jobs is on a worker thread
  // (their outcomes are dropped).
  void cancelAndWait();

  bool isBusy() const { return current_ != nullptr; }
  // The current (or last) job's name.
  QString what() const { return what_; }
  // Whether the current job has been asked to stop.
  bool isCancelling() const;

  // The pool every job runs on.
  static QThreadPool& pool();

 signals:
  void started(const QString& what);
  // permille in [0, 1000]; at most once a frame, only when it changed.
  void progressChanged(int permille);
  void stepChanged(const QString& step);
  // After the job's Finish has run.
  void finished();
  // `message` is the exception's text (an InputError names the file and the problem).
  void failed(const QString& message);
  void cancelled();
  void busyChanged(bool busy);

 private:
  class Job;
  struct Tracker;
  enum class Outcome { Done, Failed, Cancelled };
  void poll();
  void end(const std::shared_ptr<Job>& job, Outcome outcome, const Finish& finish, const QString& message);

  std::shared_ptr<Tracker> tracker_;  // counts this runner's jobs still on a worker thread
  std::shared_ptr<Job> current_;
  QString what_;
  QTimer frameTimer_;
  int shownPermille_ = -1;
  unsigned shownStep_ = 0;
};

}  // namespace wb
