// MainWindow's menus, toolbar and document commands: open, save, recent
// files, the unsaved-changes prompt, fablet selection and one-click export.
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUrl>
#include <cstdio>

#include "core/common/error.h"
#include "core/export/printer_profile.h"
#include "ui/editor/code_editor.h"
#include "ui/editor/fablet_editor.h"
#include "ui/editor/find_bar.h"
#include "ui/preview/slice_preview.h"
#include "ui/vtk/slice_image_view.h"
#include "ui/window/export_job.h"
#include "ui/window/main_window.h"
#include "ui/window/recent_files.h"
#include "ui/window/world_document.h"

namespace openfab::ui {
namespace {

QString formatEta(double seconds) {
  if (seconds < 0) return QObject::tr("ETA --");
  const int s = int(seconds + 0.5);
  return s >= 60 ? QObject::tr("ETA %1 min %2 s").arg(s / 60).arg(s % 60) : QObject::tr("ETA %1 s").arg(s);
}

}  // namespace

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(QIcon::fromTheme("document-open"), tr("&Open World..."), this, [this] {
    if (!confirmDiscard()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open fab world"),
                                                      QSettings().value("lastDir").toString(),
                                                      tr("Fab worlds (*.fab);;All files (*)"));
    if (!path.isEmpty()) openWorld(path);
  });
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  QAction* save = file->addAction(QIcon::fromTheme("document-save"), tr("&Save"), this, [this] { saveWorld(); });
  save->setShortcut(QKeySequence::Save);
  QAction* saveAs = file->addAction(tr("Save &As..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save fab world"), QSettings().value("lastDir").toString(),
                                                      tr("Fab worlds (*.fab)"));
    if (!path.isEmpty()) saveWorldAs(path);
  });
  saveAs->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  CodeEditor* code = fabletEditor_->editor();
  QAction* undo = edit->addAction(tr("&Undo"), code, &QPlainTextEdit::undo);
  undo->setShortcut(QKeySequence::Undo);
  connect(code, &QPlainTextEdit::undoAvailable, undo, &QAction::setEnabled);
  QAction* redo = edit->addAction(tr("&Redo"), code, &QPlainTextEdit::redo);
  redo->setShortcut(QKeySequence::Redo);
  connect(code, &QPlainTextEdit::redoAvailable, redo, &QAction::setEnabled);
  undo->setEnabled(false);
  redo->setEnabled(false);
  edit->addAction(tr("&Find in Fablet..."), fabletEditor_->findBar(), &FindBar::open)
      ->setShortcut(QKeySequence::Find);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Next Layer"), this, [this] { showLayer(layerSlider_->value() + 1); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Up));
  view->addAction(tr("&Previous Layer"), this, [this] { showLayer(std::max(0, layerSlider_->value() - 1)); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Down));
  view->addAction(tr("&Fit Slice"), sliceView_, &SliceImageView::fitToView)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));

  QMenu* exportMenu = menuBar()->addMenu(tr("E&xport"));
  QAction* exportAction = exportMenu->addAction(QIcon::fromTheme("document-send"), tr("&Export to Printer..."), this,
                                                [this] { exportWorld(); });
  exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  QMenu* profiles = exportMenu->addMenu(tr("Printer &Profile"));
  profileGroup_ = new QActionGroup(this);
  for (const std::string& name : exporter::availableProfiles()) {
    QAction* a = profiles->addAction(QString::fromStdString(name));
    a->setCheckable(true);
    profileGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, a] { setExportProfile(a->text()); });
  }
  const QString remembered = QSettings().value("exportProfile").toString();
  if (!remembered.isEmpty())
    setExportProfile(remembered);
  else if (!profileGroup_->actions().isEmpty())
    setExportProfile(profileGroup_->actions().front()->text());

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName("mainToolbar");
  tools->addAction(open);
  tools->addAction(save);
  tools->addSeparator();
  tools->addAction(exportAction);
  auto* profileButton = new QToolButton;
  profileButton->setMenu(profiles);
  profileButton->setPopupMode(QToolButton::InstantPopup);
  profileButton->setToolTip(tr("Printer profile for export"));
  connect(profileGroup_, &QActionGroup::triggered, profileButton, [profileButton](QAction* a) { profileButton->setText(a->text()); });
  profileButton->setText(exportProfile_);
  tools->addWidget(profileButton);

  connect(exportJob_, &ExportJob::progress, this, [this](int done, int total, double eta) {
    exportProgress_->setRange(0, std::max(1, total));
    exportProgress_->setValue(done);
    exportEta_->setText(formatEta(eta));
  });
  auto endExport = [this] { setExportWidgetsVisible(false); };
  connect(exportJob_, &ExportJob::finished, this, [this, endExport](const QString& dir, double seconds) {
    endExport();
    previewStatus_->setText(tr("Exported to %1 in %2 s").arg(dir).arg(seconds, 0, 'f', 1));
    Q_EMIT exportFinished(dir);
    if (QApplication::platformName() != "offscreen" && !qEnvironmentVariableIsSet("OPENFAB_STUDIO_NO_DIALOGS")) {
      QMessageBox box(QMessageBox::Information, tr("Export finished"),
                      tr("The print was exported to\n%1").arg(dir), QMessageBox::Ok, this);
      QPushButton* show = box.addButton(tr("Show Folder"), QMessageBox::ActionRole);
      box.exec();
      if (box.clickedButton() == show) QDesktopServices::openUrl(QUrl::fromLocalFile(dir));
    }
  });
  connect(exportJob_, &ExportJob::cancelled, this, [this, endExport] {
    endExport();
    previewStatus_->setText(tr("Export cancelled"));
  });
  connect(exportJob_, &ExportJob::failed, this, [this, endExport](const QString& message) {
    endExport();
    previewStatus_->setText(tr("Export failed: %1").arg(message));
    Q_EMIT exportFailed(message);
  });
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  for (const QString& path : recentFiles())
    recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (confirmDiscard()) openWorld(path);
    })->setToolTip(path);
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

bool MainWindow::openWorld(const QString& path) {
  try {
    document_->open(std::filesystem::path(path.toStdString()));
  } catch (const std::exception& e) {
    // Also on stderr: the message names the file and line, or the object
    // and field, and scripts starting the Studio see it there.
    std::fprintf(stderr, "openfab-studio: %s\n", e.what());
    previewStatus_->setText(tr("Cannot open %1").arg(path));
    if (!qEnvironmentVariableIsSet("OPENFAB_STUDIO_NO_DIALOGS"))
      QMessageBox::warning(this, tr("Cannot open fab world"), QString::fromStdString(e.what()));
    return false;
  }
  addRecentFile(path);
  QSettings().setValue("lastDir", QFileInfo(path).absolutePath());
  rebuildRecentMenu();
  updateTitle();
  return true;
}

void MainWindow::storeFabletText() {
  if (fabletEditor_->isModified() && !fabletEditor_->path().isEmpty())
    document_->setFabletSource(std::filesystem::path(fabletEditor_->path().toStdString()), fabletEditor_->source());
}

bool MainWindow::saveWorld() {
  if (!document_->hasFile()) return false;
  return saveWorldAs(QString::fromStdString(document_->path().string()));
}

bool MainWindow::saveWorldAs(const QString& path) {
  try {
    storeFabletText();
    document_->saveAs(std::filesystem::path(path.toStdString()));
    fabletEditor_->markSaved();
  } catch (const std::exception& e) {
    if (!qEnvironmentVariableIsSet("OPENFAB_STUDIO_NO_DIALOGS"))
      QMessageBox::warning(this, tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
  addRecentFile(path);
  rebuildRecentMenu();
  updateTitle();
  return true;
}

void MainWindow::setExportProfile(const QString& profile) {
  exportProfile_ = profile;
  QSettings().setValue("exportProfile", profile);
  if (!profileGroup_) return;
  for (QAction* a : profileGroup_->actions()) a->setChecked(a->text() == profile);
}

void MainWindow::exportWorld(const QString& outputDir) {
  if (document_->world().objects.empty() || exportJob_->running()) return;
  QString dir = outputDir;
  if (dir.isEmpty()) {
    const QString start = QSettings().value("exportDir", QDir::homePath()).toString();
    dir = QFileDialog::getExistingDirectory(this, tr("Export %1 into folder").arg(exportProfile_), start);
    if (dir.isEmpty()) return;
    QSettings().setValue("exportDir", dir);
  }
  exportProgress_->setRange(0, 0);  // busy until the first slab reports
  setExportWidgetsVisible(true);
  exportEta_->setText(formatEta(-1));
  previewStatus_->setText(tr("Exporting for %1...").arg(exportProfile_));
  exportJob_->start(document_->snapshot(), exportProfile_, std::filesystem::path(dir.toStdString()),
                    runtime_(builds_));
}

void MainWindow::openFabletOf(int object) {
  const auto& objects = document_->world().objects;
  if (object >= 0 && object < int(objects.size()) && objects[object].fablet) openFablet(objects[object].fablet->path);
}

void MainWindow::openFablet(const std::filesystem::path& fablet) {
  const QString path = QString::fromStdString(fablet.string());
  if (fabletEditor_->path() == path) return;
  storeFabletText();
  try {
    fabletEditor_->setFablet(path, document_->fabletSource(fablet));
  } catch (const InputError& e) {
    previewStatus_->setText(QString::fromStdString(e.what()));
  }
}

void MainWindow::updateTitle() {
  const QString name = document_->hasFile() ? QString::fromStdString(document_->path().filename().string())
                                            : tr("untitled");
  setWindowModified(document_->isModified() || fabletEditor_->isModified());
  setWindowTitle(tr("%1[*] - OpenFab Studio").arg(name));
}

bool MainWindow::confirmDiscard() {
  if (!document_->isModified() && !fabletEditor_->isModified()) return true;
  const auto choice = QMessageBox::question(this, tr("Unsaved changes"),
                                            tr("The fab world has unsaved changes. Save them first?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                            QMessageBox::Save);
  if (choice == QMessageBox::Cancel) return false;
  return choice == QMessageBox::Discard || saveWorld();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  exportJob_->cancel();
  event->accept();
}

}  // namespace openfab::ui
