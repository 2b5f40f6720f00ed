#pragma once
// One-click export: runs the same code as `openfab export`
// (exporter::exportWorld) for the chosen printer profile on a worker
// thread, reporting progress with an ETA, cancellable at any slab.
#include <filesystem>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "core/common/cancel.h"
#include "core/engine/placed_object.h"
#include "core/world/fab_world.h"

namespace openfab::ui {

class ExportJob : public QObject {
  Q_OBJECT

 public:
  explicit ExportJob(QObject* parent = nullptr);
  ~ExportJob() override;

  // `profile` is a profile name or a .json path (as `openfab export
  // --printer`). Returns false if an export is already running.
  bool start(std::shared_ptr<const world::FabWorld> world, const QString& profile,
             const std::filesystem::path& outputDir, engine::StageFactory stages);
  void cancel();
  bool running() const { return watcher_.isRunning(); }

 Q_SIGNALS:
  void progress(int layersDone, int layersTotal, double etaSeconds);
  void finished(const QString& outputDir, double seconds);
  void failed(const QString& message);
  void cancelled();

 private:
  std::shared_ptr<CancelToken> cancel_;
  QFutureWatcher<void> watcher_;
};

}  // namespace openfab::ui
