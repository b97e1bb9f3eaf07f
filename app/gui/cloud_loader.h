#pragma once
// Loads clouds on a worker thread so that the event loop never blocks
// (DESIGN §2), through the GUI's JobRunner: progress at most once a frame,
// results on the GUI thread; a newer job makes older ones stale (their
// results are ignored).
#include <QMetaType>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "algorithms/core/cloud.h"
#include "algorithms/core/progress.h"
#include "widgets/job_runner.h"

namespace wb {

struct CloudGeometry;

struct LoadedCloud {
  QString path;  // the file, or the description of a derived cloud
  CloudPtr cloud;
  std::shared_ptr<CloudGeometry> geometry;  // ready for CloudView::setGeometry
  double seconds = 0;
};

class CloudLoader : public QObject {
  Q_OBJECT

 public:
  // Makes a cloud on the worker thread; throws InputError for bad input and
  // Cancelled when progress.isCancelled().
  using Job = std::function<std::shared_ptr<const Cloud>(Progress& progress)>;

  explicit CloudLoader(QObject* parent = nullptr);
  // Cancels and waits for the running jobs.
  ~CloudLoader() override;

  // Reads a cloud file with wb::readCloud.
  void load(const QString& path);
  // Runs any job that makes a cloud (e.g. scaling the shown one); `what`
  // names it in messages.
  void run(const QString& what, Job job);
  void cancel();
  bool isBusy() const { return jobs_.isBusy(); }

 signals:
  void started(const QString& what);
  void progressChanged(int permille);
  void stepChanged(const QString& step);
  void loaded(const wb::LoadedCloud& result);
  // `message` is the InputError text (it names the file and the problem).
  void failed(const QString& what, const QString& message);
  void cancelled(const QString& what);
  void busyChanged(bool busy);

 private:
  JobRunner jobs_;
};

}  // namespace wb

Q_DECLARE_METATYPE(wb::LoadedCloud)
