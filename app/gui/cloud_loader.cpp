#include "app/gui/cloud_loader.h"

#include <QElapsedTimer>
#include <new>

#include "algorithms/io/cloud_io.h"
#include "widgets/view/cloud_view.h"

namespace wb {

CloudLoader::CloudLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<wb::LoadedCloud>();  // for QSignalSpy and queued connections
  connect(&jobs_, &JobRunner::started, this, &CloudLoader::started);
  connect(&jobs_, &JobRunner::progressChanged, this, &CloudLoader::progressChanged);
  connect(&jobs_, &JobRunner::stepChanged, this, &CloudLoader::stepChanged);
  connect(&jobs_, &JobRunner::busyChanged, this, &CloudLoader::busyChanged);
  connect(&jobs_, &JobRunner::cancelled, this, [this] { emit cancelled(jobs_.what()); });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& error) {
    // InputError names the file and the problem; anything unexpected gets the file put in front.
    const QString what = jobs_.what();
    emit failed(what, error.contains(what) ? error : what + QStringLiteral(": ") + error);
  });
}

CloudLoader::~CloudLoader() { jobs_.cancelAndWait(); }

void CloudLoader::load(const QString& path) {
  const std::string file = path.toStdString();
  run(path, [file](Progress& progress) -> std::shared_ptr<const Cloud> { return readCloud(file, {}, progress); });
}

void CloudLoader::run(const QString& what, Job job) {
  jobs_.start(what, [this, what, job = std::move(job)](Progress& progress) -> JobRunner::Finish {
    QElapsedTimer timer;
    timer.start();
    LoadedCloud result;
    try {
      SubProgress reading(progress, 0.0, 0.9);
      std::shared_ptr<const Cloud> cloud = job(reading);
      // An empty cloud is valid for the reader; there is nothing to show or work on, so it is an error here.
      if (!cloud || cloud->empty()) {
        const std::size_t dropped = cloud ? cloud->dropped : 0;
        throw InputError(what.toStdString() + ": no points" +
                         (dropped ? " (all " + std::to_string(dropped) + " points are NaN or Inf)" : ""));
      }
      progress.checkCancelled();
      progress.setStep("preparing the view");
      result.path = what;
      result.cloud = cloud;
      result.geometry = CloudView::prepare(cloud);
    } catch (const std::bad_alloc&) {
      throw InputError(what.toStdString() + ": not enough memory to load it");
    }
    progress.setProgress(1.0);
    result.seconds = timer.elapsed() / 1000.0;
    return [this, result] { emit loaded(result); };
  });
}

void CloudLoader::cancel() { jobs_.cancel(); }

}  // namespace wb
