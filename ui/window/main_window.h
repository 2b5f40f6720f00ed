#pragma once
// The OpenFab Studio main window: the World panel (left), the 3D world,
// slice and support-map views (centre) over the layer slider, the fablet
// editor (right), one-click export on the toolbar, and a status bar with
// the compute device, memory and export progress. The window wires these
// together; the engine's work happens in SlicePreview and ExportJob.
#include <filesystem>
#include <memory>
#include <string>

#include <QFutureWatcher>
#include <QMainWindow>
#include <QTimer>

#include "ui/preview/fablet_runtime.h"
#include "ui/preview/slice_result.h"

class QActionGroup;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QSlider;
class QSpinBox;
class QTabWidget;
class QToolButton;

namespace openfab::ui {

class ExportJob;
class FabletEditor;
class SliceImageView;
class SlicePreview;
class WorldDocument;
class WorldPanel;
class WorldView;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Fablets run on the compute device `computeDevice` selects
  // (gpu::chooseDevice; empty: the best one), which the status bar names.
  explicit MainWindow(const std::string& computeDevice, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a world; on bad input shows the error (file:line:col or object
  // and field) and returns false, keeping the current world.
  bool openWorld(const QString& path);
  bool saveWorld();
  bool saveWorldAs(const QString& path);
  // Starts the one-click export into `outputDir` (empty: ask the user).
  void exportWorld(const QString& outputDir = {});
  void showLayer(int layer);

  void setExportProfile(const QString& profile);

  WorldDocument& document() const { return *document_; }
  WorldPanel* worldPanel() const { return worldPanel_; }
  FabletEditor* fabletEditor() const { return fabletEditor_; }
  WorldView* worldView() const { return worldView_; }
  SliceImageView* sliceView() const { return sliceView_; }
  SliceImageView* supportView() const { return supportView_; }
  SlicePreview* preview() const { return preview_; }
  ExportJob* exportJob() const { return exportJob_; }
  QTabWidget* views() const { return views_; }
  // The slice on screen (null before the first one arrives).
  std::shared_ptr<const SliceResult> shownSlice() const { return shown_; }
  QString hoverText() const;

 Q_SIGNALS:
  void sliceShown(int layer);
  void exportFinished(const QString& outputDir);
  void exportFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildViews();
  void buildActions();
  void buildStatusBar(const std::string& computeDevice);
  void rebuildRecentMenu();
  void refreshPreview();
  void onWorldReplaced();
  void onSliceReady(std::shared_ptr<const SliceResult> slice);
  void onRenderFailed(const QString& message);
  void refreshSupportMap();
  void openFabletOf(int object);
  void openFablet(const std::filesystem::path& fablet);
  void updateTitle();
  void updateMemory();
  void setExportWidgetsVisible(bool visible);
  bool confirmDiscard();
  void storeFabletText();

  FabletRuntime runtime_;
  FabletBuilds builds_;
  WorldDocument* document_;
  WorldPanel* worldPanel_ = nullptr;
  FabletEditor* fabletEditor_ = nullptr;
  WorldView* worldView_ = nullptr;
  SliceImageView* sliceView_ = nullptr;
  SliceImageView* supportView_ = nullptr;
  QTabWidget* views_ = nullptr;
  SlicePreview* preview_;
  ExportJob* exportJob_;
  std::shared_ptr<const SliceResult> shown_;

  QSlider* layerSlider_ = nullptr;
  QSpinBox* layerSpin_ = nullptr;
  QLabel* heightLabel_ = nullptr;
  QComboBox* ditherBox_ = nullptr;  // the world's render.dither
  QLabel* hoverLabel_ = nullptr;
  QLabel* previewStatus_ = nullptr;
  QLabel* deviceLabel_ = nullptr;
  QLabel* memoryLabel_ = nullptr;
  QProgressBar* exportProgress_ = nullptr;
  QLabel* exportEta_ = nullptr;
  QToolButton* exportCancel_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QActionGroup* profileGroup_ = nullptr;
  QString exportProfile_;
  QTimer memoryTimer_;
  QFutureWatcher<QString> deviceProbe_;
};

}  // namespace openfab::ui
