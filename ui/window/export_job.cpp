#include "ui/window/export_job.h"

#include <QtConcurrent/QtConcurrentRun>

#include "core/common/error.h"
#include "core/export/export_world.h"
#include "core/export/printer_profile.h"

namespace openfab::ui {

ExportJob::ExportJob(QObject* parent) : QObject(parent) {}

ExportJob::~ExportJob() {
  cancel();
  watcher_.waitForFinished();
}

bool ExportJob::start(std::shared_ptr<const world::FabWorld> world, const QString& profile,
                      const std::filesystem::path& outputDir, engine::StageFactory stages) {
  if (running()) return false;
  cancel_ = std::make_shared<CancelToken>();
  const std::string profileName = profile.toStdString();
  watcher_.setFuture(QtConcurrent::run([this, world, profileName, outputDir, stages, token = cancel_] {
    const QString dir = QString::fromStdString(outputDir.string());
    try {
      const exporter::PrinterProfile printer = exporter::loadPrinterProfile(profileName);
      engine::RenderOptions render;
      render.cancel = token.get();
      render.stages = stages;
      render.jobName = world->file.empty() ? "studio" : world->file.stem().string();
      render.progress = [this](const engine::Progress& p) {
        const double eta = p.layersDone > 0 ? p.seconds * (p.layersTotal - p.layersDone) / p.layersDone : -1;
        QMetaObject::invokeMethod(this, [this, p, eta] { Q_EMIT progress(p.layersDone, p.layersTotal, eta); },
                                  Qt::QueuedConnection);
      };
      exporter::PrinterExportOptions output;
      output.outputDir = outputDir;
      const output::RenderStats stats = exporter::exportWorld(*world, printer, output, render);
      QMetaObject::invokeMethod(this, [this, dir, s = stats.wallSeconds] { Q_EMIT finished(dir, s); },
                                Qt::QueuedConnection);
    } catch (const CancelledError&) {
      QMetaObject::invokeMethod(this, [this] { Q_EMIT cancelled(); }, Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(this, [this, message] { Q_EMIT failed(message); }, Qt::QueuedConnection);
    }
  }));
  return true;
}

void ExportJob::cancel() {
  if (cancel_) cancel_->cancel();
}

}  // namespace openfab::ui
