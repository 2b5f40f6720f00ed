// OpenFab Studio end to end, under Xvfb: open a world, edit it from the
// World panel and the fablet editor, watch the slice view's pixels (fablets
// run in the OpenFL fablet runtime, on lavapipe without a GPU), and export
// from the UI. Screenshots of the window go to test-artifacts/.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>

#include <cstdlib>

#include "tests/ui/gui_test_support.h"
#include "ui/editor/code_editor.h"
#include "ui/editor/fablet_editor.h"
#include "ui/editor/problems_list.h"
#include "ui/preview/slice_preview.h"
#include "ui/vtk/slice_image_view.h"
#include "ui/window/export_job.h"
#include "ui/window/main_window.h"
#include "ui/window/world_document.h"
#include "ui/window/world_panel.h"

using namespace openfab;
using openfab::ui::MainWindow;
using openfab::ui::test::differingPixels;
using openfab::ui::test::saveScreenshot;

namespace {

const QString kData = QString(OPENFAB_SOURCE_DIR) + "/tests/ui/data/";
constexpr int kSliceTimeoutMs = 60000;
// No compute/device setting: the best device, as the Studio picks it
// (lavapipe on a machine without a GPU).
const std::string kBestDevice;

// Waits until the window shows `layer` as of the current world state.
bool waitForSlice(MainWindow& window, int layer) {
  return QTest::qWaitFor(
      [&] {
        const auto slice = window.shownSlice();
        return slice && slice->layer == layer && slice->generation == window.preview()->generation();
      },
      kSliceTimeoutMs);
}

// The slice shown after `old`, or `old` itself if none came in time.
std::shared_ptr<const ui::SliceResult> nextSlice(MainWindow& window, std::shared_ptr<const ui::SliceResult> old) {
  if (!QTest::qWaitFor([&] { return window.shownSlice() && window.shownSlice() != old; }, kSliceTimeoutMs))
    return old;
  return window.shownSlice();
}

// Shows `window` on the X server and opens `world` in it.
bool showWithWorld(MainWindow& window, const QString& world) {
  window.resize(1400, 850);
  window.show();
  return QTest::qWaitForWindowExposed(&window) && window.openWorld(world);
}

// Opens the marble cube and waits for its fablet's build and the first
// slice rendered with it (the build's arrival starts a new generation).
bool openMarbleCube(MainWindow& window) {
  return showWithWorld(window, kData + "marble-cube.fab") &&
         QTest::qWaitFor([&] { return window.fabletEditor()->lastGoodBuild() != nullptr; }, kSliceTimeoutMs) &&
         waitForSlice(window, 0);
}

int countSlot(const ui::SliceResult& slice, int slot) {
  return int(std::count(slice.slots.begin(), slice.slots.end(), std::uint8_t(slot)));
}

QString statusText(MainWindow& window) {
  QStringList texts;
  for (const QLabel* label : window.statusBar()->findChildren<QLabel*>()) texts << label->text();
  return texts.join(" | ");
}

// Picks a material (or texture) for a uniform in the World panel, as
// choosing it from the list does.
void pickUniform(MainWindow& window, const QString& uniform, const QString& value) {
  auto* box = qobject_cast<QComboBox*>(window.worldPanel()->editor("uniform:" + uniform));
  QVERIFY(box);
  const int i = box->findText(value);
  QVERIFY(i >= 0);
  box->setCurrentIndex(i);
  Q_EMIT box->activated(i);
}

// Clicks a button of the World panel's object editors.
void clickPanelButton(MainWindow& window, const QString& name) {
  QPushButton* button = nullptr;
  QVERIFY(QTest::qWaitFor([&] { return (button = qobject_cast<QPushButton*>(window.worldPanel()->editor(name))); }, 5000));
  QTest::mouseClick(button, Qt::LeftButton);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    // Keep the user's QSettings out of it, and what an earlier run (of this
    // or another checkout) left there: a remembered export profile from a
    // checkout since deleted showed in the toolbar.
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    qputenv("OPENFAB_STUDIO_NO_DIALOGS", "1");
  }

  // The built-in sample: the red core has priority over the bunny. Giving it
  // a lower priority than the bunny hands its voxels to the bunny, which the
  // slice view must show at once.
  void priorityEditChangesSlicePixels() {
    MainWindow window(kBestDevice);
    QVERIFY(showWithWorld(window, QString(OPENFAB_SOURCE_DIR) + "/samples/default.fab"));
    const int coreLayer = int(18.0 / window.document().world().printer.layerThicknessMm);
    QVERIFY(waitForSlice(window, 0));
    window.showLayer(coreLayer);
    QVERIFY(waitForSlice(window, coreLayer));
    const auto before = window.shownSlice();
    const int redSlot = before->printer.slotOf(2);
    QVERIFY(countSlot(*before, redSlot) > 1000);
    const QImage beforePixels = window.sliceView()->grabFramebuffer();
    saveScreenshot(window, "studio_default_sample_slice");

    window.worldPanel()->selectObject(1);
    auto* priority = qobject_cast<QSpinBox*>(window.worldPanel()->editor("priority"));
    QVERIFY(priority);
    priority->setValue(-1);
    const auto after = nextSlice(window, before);
    QVERIFY(after != before);
    QCOMPARE(after->layer, coreLayer);
    // The sphere pokes out of the bunny; only the part inside changes hands.
    QVERIFY(countSlot(*after, redSlot) < countSlot(*before, redSlot) - 1000);
    QVERIFY(differingPixels(beforePixels, window.sliceView()->grabFramebuffer()) > 500);
    QVERIFY(window.document().isModified());

    window.views()->setCurrentIndex(1);
    QTest::qWait(300);
    saveScreenshot(window, "studio_default_sample_3d");
    window.views()->setCurrentIndex(2);
    QTest::qWait(300);
    saveScreenshot(window, "studio_default_sample_support_map");
  }

  // A displaced surface can reach above its mesh (the cube's faces move
  // 2 mm out: 56 layers, not the mesh's 48). The slider follows the
  // rendered print, and the top layer shows the displaced face.
  void sliceCountFollowsTheDisplacedSurface() {
    MainWindow window(kBestDevice);
    QVERIFY(showWithWorld(window, kData + "offset-cube.fab"));
    QVERIFY(QTest::qWaitFor([&] { return window.preview()->layerCount() == 56; }, kSliceTimeoutMs));
    window.showLayer(55);
    QVERIFY(waitForSlice(window, 55));
    const auto top = window.shownSlice();
    // The top face itself: 10 x 10 mm at 0.254 mm voxels, about 1550.
    QVERIFY(countSlot(*top, top->printer.slotOf(1)) > 1200);
  }

  // Typing in the fablet editor re-renders the slice with the new text
  // once typing pauses and the compile finishes, before anything is saved.
  // veins() is the voxel's share of the light material; halving it darkens
  // the marble.
  void fabletTextEditChangesSlicePixels() {
    MainWindow window(kBestDevice);
    QVERIFY(openMarbleCube(window));
    const auto before = window.shownSlice();
    const int light = before->printer.slotOf(1);
    QVERIFY(countSlot(*before, light) > 1000);
    const QImage beforePixels = window.sliceView()->grabFramebuffer();

    ui::FabletEditor& editor = *window.fabletEditor();
    QTextCursor constant = editor.editor()->document()->find("0.5 + 0.5 * sin");
    QVERIFY(!constant.isNull());
    QElapsedTimer clock;
    clock.start();
    constant.insertText("0.25 + 0.25 * sin");
    const auto after = nextSlice(window, before);
    const qint64 editToSliceMs = clock.elapsed();
    QVERIFY(after != before);
    QVERIFY(editor.lastGoodBuild()->source.find("0.25 + 0.25 * sin") != std::string::npos);
    QVERIFY2(countSlot(*after, light) < countSlot(*before, light) * 3 / 4,
             qPrintable(QString("light voxels %1 -> %2").arg(countSlot(*before, light)).arg(countSlot(*after, light))));
    QVERIFY(differingPixels(beforePixels, window.sliceView()->grabFramebuffer()) > 500);
    QVERIFY(!window.document().isModified());  // the edit lives in the editor until saved
    qInfo("edit to slice: %lld ms, including the %d ms typing pause", editToSliceMs,
          ui::FabletEditor::kRecompileDelayMs);
    saveScreenshot(window, "studio_fablet_text_edit");
  }

  // Uniform edits in the World panel reach the fablet runtime and the
  // slice: a number (the vein frequency) and a material name. The hover
  // readout names the voxel's material and mixture.
  void uniformEditChangesSlicePixels() {
    MainWindow window(kBestDevice);
    QVERIFY(openMarbleCube(window));
    const auto before = window.shownSlice();
    const int light = before->printer.slotOf(1);
    const int red = before->printer.slotOf(3);
    const QImage beforePixels = window.sliceView()->grabFramebuffer();

    QMouseEvent move(QEvent::MouseMove, QPointF(window.sliceView()->width() / 2.0, window.sliceView()->height() / 2.0),
                     window.sliceView()->mapToGlobal(QPointF(0, 0)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(window.sliceView(), &move);
    QVERIFY2(window.hoverText().contains("voxel (") && window.hoverText().contains("mixture"),
             qPrintable(window.hoverText()));

    window.worldPanel()->selectObject(0);
    auto* scale = qobject_cast<QDoubleSpinBox*>(window.worldPanel()->editor("uniform:scale[0]"));
    QVERIFY(scale);
    scale->setValue(0.2);
    const auto afterScale = nextSlice(window, before);
    QVERIFY(afterScale != before);
    QVERIFY(differingPixels(beforePixels, window.sliceView()->grabFramebuffer()) > 500);
    QCOMPARE(window.document().world().objects[0].fablet->uniforms.at("scale").get<double>(), 0.2);
    saveScreenshot(window, "studio_uniform_edit");

    pickUniform(window, "light", "red");
    const auto afterLight = nextSlice(window, afterScale);
    QVERIFY(afterLight != afterScale);
    QCOMPARE(countSlot(*afterLight, light), 0);
    // The light voxels turn red; the dither's choices stay (same mixtures),
    // but for exact ties between two errors, which go to the lower slot,
    // and red's slot is above dark's where light's was below: a handful
    // of voxels in thousands.
    const int expectedRed = countSlot(*afterScale, red) + countSlot(*afterScale, light);
    QVERIFY(expectedRed > 1000);
    QVERIFY2(std::abs(countSlot(*afterLight, red) - expectedRed) <= expectedRed / 500,
             qPrintable(QString("%1 red, expected %2").arg(countSlot(*afterLight, red)).arg(expectedRed)));
  }

  // The dither chooser under the slice: the world's render.dither, which
  // the preview follows. Marble's mixtures turn from threshold halves into
  // a Floyd-Steinberg pattern; tiles need a tile library the cube lacks.
  void ditherChoiceChangesTheSlice() {
    MainWindow window(kBestDevice);
    QVERIFY(openMarbleCube(window));
    auto* dither = window.findChild<QComboBox*>("dither");
    QVERIFY(dither);
    QCOMPARE(dither->currentText(), QString("threshold"));
    auto* methods = qobject_cast<QStandardItemModel*>(dither->model());
    QVERIFY(methods && !methods->item(dither->findText("tiles"))->isEnabled());
    const auto before = window.shownSlice();
    const int i = dither->findText("floyd-steinberg");
    dither->setCurrentIndex(i);
    Q_EMIT dither->activated(i);
    QCOMPARE(window.document().world().render.dither, std::string("floyd-steinberg"));
    const auto after = nextSlice(window, before);
    QVERIFY(after != before);
    QVERIFY(after->slots != before->slots);
    QVERIFY(window.document().isModified());
  }

  // Breaking the fablet underlines the error at its line, lists it in the
  // problems list (activating the entry jumps there), and keeps the last
  // good build and slice: no new render starts. Fixing it rebuilds and
  // refreshes the slice.
  void invalidFabletShowsDiagnosticAndKeepsLastGoodSlice() {
    MainWindow window(kBestDevice);
    QVERIFY(openMarbleCube(window));
    ui::FabletEditor& editor = *window.fabletEditor();
    QVERIFY(editor.path().endsWith("marble.ofl"));
    const auto goodBuild = editor.lastGoodBuild();
    const auto goodSlice = window.shownSlice();
    const QImage goodPixels = window.sliceView()->grabFramebuffer();
    const std::uint64_t generation = window.preview()->generation();

    // Line 17 is `float v = veins(attr.voxelCenter);`: call an undefined
    // function there.
    const int line = 17;
    QTextCursor cursor(editor.editor()->document()->findBlockByNumber(line - 1));
    QVERIFY(cursor.block().text().contains("veins(attr.voxelCenter)"));
    cursor.movePosition(QTextCursor::EndOfBlock);
    cursor.insertText(" float w = noSuchFunction(v);");
    QSignalSpy failed(&editor, &ui::FabletEditor::buildFailed);
    QVERIFY(failed.wait(kSliceTimeoutMs));
    QVERIFY(!editor.diagnostics().empty());
    QCOMPARE(editor.diagnostics().front().line, line);
    QVERIFY(editor.diagnostics().front().message.contains("noSuchFunction"));
    QCOMPARE(editor.problems()->count(), int(editor.diagnostics().size()));
    QVERIFY(editor.problems()->item(0)->text().startsWith(QString("%1:").arg(line)));
    QCOMPARE(editor.lastGoodBuild(), goodBuild);
    QTest::qWait(500);  // time for any (wrong) refresh to arrive
    QCOMPARE(window.preview()->generation(), generation);
    QCOMPARE(window.shownSlice(), goodSlice);
    QCOMPARE(differingPixels(goodPixels, window.sliceView()->grabFramebuffer()), 0);
    saveScreenshot(window, "studio_fablet_error");

    editor.editor()->moveCursor(QTextCursor::Start);
    Q_EMIT editor.problems()->itemActivated(editor.problems()->item(0));
    QCOMPARE(editor.editor()->textCursor().blockNumber() + 1, line);

    editor.editor()->undo();
    QSignalSpy succeeded(&editor, &ui::FabletEditor::buildSucceeded);
    QVERIFY(succeeded.wait(kSliceTimeoutMs));
    QVERIFY(editor.diagnostics().empty());
    QVERIFY(editor.lastGoodBuild() != goodBuild);
    QVERIFY(nextSlice(window, goodSlice) != goodSlice);
    QVERIFY(window.preview()->generation() > generation);
  }

  // What the fablet runtime rejects when it binds a world state (a material
  // the printer lacks, a uniform the object does not bind) shows in the
  // status bar and the problems list; the last good slice stays until a
  // state renders again.
  void runtimeErrorsShowAndKeepLastGoodSlice() {
    MainWindow window(kBestDevice);
    QVERIFY(openMarbleCube(window));
    ui::FabletEditor& editor = *window.fabletEditor();
    const ui::ProblemsList& problems = *editor.problems();
    const auto good = window.shownSlice();
    const QImage goodPixels = window.sliceView()->grabFramebuffer();
    QSignalSpy failed(window.preview(), &ui::SlicePreview::renderFailed);

    window.worldPanel()->selectObject(0);
    // A name the printer lacks can only come from the file (the panel
    // offers the printer's materials).
    window.document().setUniform(0, "light", "unobtainium");
    QVERIFY(failed.wait(kSliceTimeoutMs));
    QVERIFY2(problems.runtimeProblem().contains("'unobtainium' is not a material of the printer"),
             qPrintable(problems.runtimeProblem()));
    QCOMPARE(problems.count(), 1);
    QVERIFY2(statusText(window).contains("unobtainium"), qPrintable(statusText(window)));
    QCOMPARE(window.shownSlice(), good);
    QCOMPARE(differingPixels(goodPixels, window.sliceView()->grabFramebuffer()), 0);
    saveScreenshot(window, "studio_runtime_error");

    pickUniform(window, "light", "light");
    const auto fixed = nextSlice(window, good);
    QVERIFY(fixed != good);
    QVERIFY(problems.runtimeProblem().isEmpty());
    QCOMPARE(problems.count(), 0);
    QVERIFY(fixed->slots == good->slots);  // the same world state again

    QTextCursor declaration = editor.editor()->document()->find("float distortion;");
    QVERIFY(!declaration.isNull());
    declaration.insertText("float distortion;\n        float extra;");
    QVERIFY(failed.wait(kSliceTimeoutMs));
    QVERIFY(editor.diagnostics().empty());  // it compiles; binding fails
    QVERIFY2(problems.runtimeProblem().contains("uniform 'extra'"), qPrintable(problems.runtimeProblem()));
    QCOMPARE(window.shownSlice(), fixed);

    // The panel lists the new declaration, unset; setting it from there
    // binds again.
    QVERIFY(QTest::qWaitFor([&] { return window.worldPanel()->editor("uniform:extra[0]") != nullptr; }, 5000));
    saveScreenshot(window, "studio_unset_uniform");
    clickPanelButton(window, "set:extra");
    const auto bound = nextSlice(window, fixed);
    QVERIFY(bound != fixed);
    QVERIFY(problems.runtimeProblem().isEmpty());
    QCOMPARE(window.document().world().objects[0].fablet->uniforms.at("extra").get<double>(), 0.0);

    // Undoing the declaration leaves a value the fablet no longer declares:
    // binding rejects it, and the panel offers to remove it.
    editor.editor()->undo();
    QVERIFY(failed.wait(kSliceTimeoutMs));
    QVERIFY2(problems.runtimeProblem().contains("extra"), qPrintable(problems.runtimeProblem()));
    clickPanelButton(window, "remove:extra");
    const auto rebound = nextSlice(window, bound);
    QVERIFY(rebound != bound);
    QVERIFY(problems.runtimeProblem().isEmpty());
    QVERIFY(rebound->slots == fixed->slots);
  }

  // One-click export with a printer profile, from the UI: progress, then
  // the export folder with its manifest.
  void exportRunsFromUi() {
    MainWindow window(kBestDevice);
    QVERIFY(showWithWorld(window, kData + "small-cube.fab"));
    window.setExportProfile(kData + "test-printer.json");
    QTemporaryDir out;
    QSignalSpy finished(&window, &MainWindow::exportFinished);
    QSignalSpy failed(&window, &MainWindow::exportFailed);
    QSignalSpy progress(window.exportJob(), &ui::ExportJob::progress);
    window.exportWorld(out.path());
    QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty() || !failed.isEmpty(); }, kSliceTimeoutMs));
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
    QCOMPARE(finished.first().at(0).toString(), out.path());
    QVERIFY(!progress.isEmpty());
    QVERIFY(QFileInfo::exists(out.path() + "/export-manifest.json"));
    saveScreenshot(window, "studio_export_done");
  }
};

OPENFAB_GUI_TEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
