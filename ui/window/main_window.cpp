#include "ui/window/main_window.h"

#include <QComboBox>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "core/common/memory.h"
#include "core/dither/ditherer.h"
#include "core/openfl/compiler.h"
#include "ui/editor/fablet_editor.h"
#include "ui/editor/problems_list.h"
#include "ui/preview/slice_images.h"
#include "ui/preview/slice_preview.h"
#include "ui/preview/voxel_readout.h"
#include "ui/vtk/slice_image_view.h"
#include "ui/vtk/world_view.h"
#include "ui/window/export_job.h"
#include "ui/window/scene_from_world.h"
#include "ui/window/system_status.h"
#include "ui/window/world_document.h"
#include "ui/window/world_panel.h"

namespace openfab::ui {

MainWindow::MainWindow(const std::string& computeDevice, QWidget* parent)
    : QMainWindow(parent),
      runtime_(openflFabletRuntime(computeDevice)),
      document_(new WorldDocument(this)),
      preview_(new SlicePreview(this)),
      exportJob_(new ExportJob(this)) {
  setWindowIcon(QIcon(":/openfab-studio-256.png"));
  buildViews();
  buildActions();
  buildStatusBar(computeDevice);

  connect(document_, &WorldDocument::worldReplaced, this, &MainWindow::onWorldReplaced);
  connect(document_, &WorldDocument::worldChanged, this, [this] {
    worldView_->setMeshes(sceneMeshes(document_->world()), false);
    refreshPreview();
  });
  connect(document_, &WorldDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(preview_, &SlicePreview::sliceReady, this, &MainWindow::onSliceReady);
  connect(preview_, &SlicePreview::sliceCached, this, [this](const auto& slice) {
    if (shown_ && slice->layer == shown_->layer - 1) refreshSupportMap();
  });
  connect(preview_, &SlicePreview::layerCountChanged, this, [this](int count) {
    layerSlider_->setRange(0, std::max(0, count - 1));
    layerSpin_->setRange(1, std::max(1, count));
    layerSpin_->setSuffix(tr(" of %1").arg(count));
  });
  connect(preview_, &SlicePreview::renderFailed, this, &MainWindow::onRenderFailed);

  connect(fabletEditor_, &FabletEditor::buildSucceeded, this, [this](const auto& build) {
    builds_[std::filesystem::path(build->path)] = build;
    runtime_.compileAhead(*build);
    worldPanel_->setFabletInterface(std::filesystem::path(build->path), build->compiled->reflection);
    refreshPreview();
  });
  connect(fabletEditor_, &FabletEditor::buildFailed, this, [this](int errors) {
    previewStatus_->setText(tr("Fablet has %1 error(s); the preview keeps the last good build").arg(errors));
  });
  connect(fabletEditor_, &FabletEditor::modificationChanged, this, &MainWindow::updateTitle);

  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildViews() {
  worldView_ = new WorldView;
  sliceView_ = new SliceImageView;
  supportView_ = new SliceImageView;
  views_ = new QTabWidget;
  views_->addTab(sliceView_, tr("Slice"));
  views_->addTab(worldView_, tr("3D World"));
  views_->addTab(supportView_, tr("Support map"));
  supportView_->setToolTip(tr("Grey: model resting on the layer below. Red: overhang that needs support. "
                              "Support material in its own colour."));

  layerSlider_ = new QSlider(Qt::Horizontal);
  layerSlider_->setObjectName("layerSlider");
  layerSlider_->setRange(0, 0);
  layerSpin_ = new QSpinBox;
  layerSpin_->setObjectName("layerSpin");
  layerSpin_->setPrefix(tr("slice "));
  layerSpin_->setRange(1, 1);
  heightLabel_ = new QLabel;
  heightLabel_->setMinimumWidth(110);
  connect(layerSlider_, &QSlider::valueChanged, this, &MainWindow::showLayer);
  connect(layerSpin_, &QSpinBox::valueChanged, this, [this](int v) { showLayer(v - 1); });
  hoverLabel_ = new QLabel;
  hoverLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  for (SliceImageView* view : {sliceView_, supportView_})
    connect(view, &SliceImageView::voxelHovered, this, [this](int x, int y) {
      if (shown_ && x < shown_->width && y < shown_->height) hoverLabel_->setText(voxelReadout(*shown_, x, y));
    });

  auto* centre = new QWidget;
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(views_, 1);
  auto* layerRow = new QHBoxLayout;
  layerRow->addWidget(new QLabel(tr("Layer")));
  layerRow->addWidget(layerSlider_, 1);
  layerRow->addWidget(layerSpin_);
  layerRow->addWidget(heightLabel_);
  ditherBox_ = new QComboBox;
  ditherBox_->setObjectName("dither");
  ditherBox_->setToolTip(tr("How mixtures become one material per voxel (the world's render.dither; "
                            "the preview and the export use it)"));
  for (const std::string& m : dither::ditherMethods()) ditherBox_->addItem(QString::fromStdString(m));
  connect(ditherBox_, &QComboBox::activated, this,
          [this](int i) { document_->setDither(ditherBox_->itemText(i).toStdString()); });
  layerRow->addWidget(new QLabel(tr("Dither")));
  layerRow->addWidget(ditherBox_);
  layout->addLayout(layerRow);
  layout->addWidget(hoverLabel_);
  setCentralWidget(centre);

  worldPanel_ = new WorldPanel(*document_);
  auto* worldDock = new QDockWidget(tr("World"), this);
  worldDock->setObjectName("worldDock");
  worldDock->setWidget(worldPanel_);
  addDockWidget(Qt::LeftDockWidgetArea, worldDock);
  connect(worldPanel_, &WorldPanel::objectSelected, this, &MainWindow::openFabletOf);
  connect(worldPanel_, &WorldPanel::fabletSelected, this, &MainWindow::openFablet);

  fabletEditor_ = new FabletEditor(std::make_shared<OpenflCompiler>());
  auto* editorDock = new QDockWidget(tr("Fablet"), this);
  editorDock->setObjectName("fabletDock");
  editorDock->setWidget(fabletEditor_);
  addDockWidget(Qt::RightDockWidgetArea, editorDock);
  resizeDocks({worldDock, editorDock}, {300, 420}, Qt::Horizontal);
}

void MainWindow::buildStatusBar(const std::string& computeDevice) {
  previewStatus_ = new QLabel;
  deviceLabel_ = new QLabel(tr("Compute: probing..."));
  memoryLabel_ = new QLabel;
  exportProgress_ = new QProgressBar;
  exportProgress_->setMaximumWidth(200);
  exportEta_ = new QLabel;
  exportCancel_ = new QToolButton;
  exportCancel_->setText(tr("Cancel export"));
  setExportWidgetsVisible(false);
  statusBar()->addWidget(previewStatus_, 1);
  statusBar()->addPermanentWidget(exportProgress_);
  statusBar()->addPermanentWidget(exportEta_);
  statusBar()->addPermanentWidget(exportCancel_);
  statusBar()->addPermanentWidget(deviceLabel_);
  statusBar()->addPermanentWidget(memoryLabel_);
  connect(exportCancel_, &QToolButton::clicked, exportJob_, &ExportJob::cancel);

  // Vulkan start-up takes a moment; probe off the UI thread.
  connect(&deviceProbe_, &QFutureWatcher<QString>::finished, this,
          [this] { deviceLabel_->setText(tr("Compute: %1").arg(deviceProbe_.result())); });
  deviceProbe_.setFuture(QtConcurrent::run([computeDevice] { return computeDeviceDescription(computeDevice); }));
  connect(&memoryTimer_, &QTimer::timeout, this, &MainWindow::updateMemory);
  memoryTimer_.start(1000);
  updateMemory();
}

void MainWindow::setExportWidgetsVisible(bool visible) {
  exportProgress_->setVisible(visible);
  exportEta_->setVisible(visible);
  exportCancel_->setVisible(visible);
}

void MainWindow::updateMemory() {
  memoryLabel_->setText(tr("Memory: %1 (peak %2)")
                            .arg(formatBytes(double(residentBytes())))
                            .arg(formatBytes(double(peakResidentBytes()))));
}

void MainWindow::onWorldReplaced() {
  const world::FabWorld& w = document_->world();
  // Tiles need the world's tile library (render.tiles).
  auto* methods = qobject_cast<QStandardItemModel*>(ditherBox_->model());
  if (const int tiles = ditherBox_->findText("tiles"); methods && tiles >= 0)
    methods->item(tiles)->setEnabled(w.render.tiles.has_value());
  ditherBox_->setCurrentIndex(ditherBox_->findText(QString::fromStdString(w.render.dither)));
  builds_.clear();
  shown_.reset();
  worldView_->setBuildVolume(w.printer.buildVolumeMm);
  worldView_->setMeshes(sceneMeshes(w), true);
  for (std::size_t i = 0; i < w.objects.size(); ++i)
    if (w.objects[i].fablet) {
      worldPanel_->selectObject(int(i));
      break;
    }
  showLayer(0);
}

void MainWindow::refreshPreview() {
  if (document_->world().objects.empty()) return;
  previewStatus_->setText(tr("Rendering slice %1...").arg(preview_->visibleLayer() + 1));
  preview_->setWorld(document_->snapshot(), runtime_(builds_));
}

void MainWindow::showLayer(int layer) {
  if (layerSlider_->value() != layer) layerSlider_->setValue(layer);
  if (layerSpin_->value() != layer + 1) layerSpin_->setValue(layer + 1);
  const double thickness = document_->world().printer.layerThicknessMm;
  heightLabel_->setText(tr("z = %1 mm").arg((layer + 0.5) * thickness, 0, 'f', 3));
  worldView_->setSliceHeight((layer + 0.5) * thickness);
  if (preview_->visibleLayer() != layer || !shown_) preview_->showLayer(layer);
}

void MainWindow::onSliceReady(std::shared_ptr<const SliceResult> slice) {
  shown_ = slice;
  fabletEditor_->problems()->setRuntimeProblem({});
  previewStatus_->setToolTip({});
  sliceView_->setImage(slice->width, slice->height, paletteImage(*slice));
  refreshSupportMap();
  previewStatus_->setText(tr("Slice %1 of %2: %3x%4 voxels, rendered in %5 ms")
                              .arg(slice->layer + 1).arg(slice->layerCount)
                              .arg(slice->width).arg(slice->height)
                              .arg(slice->seconds * 1000.0, 0, 'f', 0));
  Q_EMIT sliceShown(slice->layer);
}

// A world state the engine or the fablet runtime rejects (an unbound or
// mistyped uniform, a runaway loop): the slice on screen stays, the reason
// goes to the status bar and the problems list until a render succeeds.
void MainWindow::onRenderFailed(const QString& message) {
  previewStatus_->setText(tr("Preview failed, showing the last good slice: %1").arg(message));
  previewStatus_->setToolTip(message);
  fabletEditor_->problems()->setRuntimeProblem(message);
}

void MainWindow::refreshSupportMap() {
  if (!shown_) return;
  const auto below = shown_->layer > 0 ? preview_->cached(shown_->layer - 1) : nullptr;
  supportView_->setImage(shown_->width, shown_->height, supportImage(*shown_, below.get()));
}

QString MainWindow::hoverText() const { return hoverLabel_->text(); }

}  // namespace openfab::ui
