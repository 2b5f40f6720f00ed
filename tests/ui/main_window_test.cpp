// OpenFab Studio end to end, under Xvfb: open a world, edit it from the
// World panel and the fablet editor, watch the slice view's pixels, and
// export from the UI. Screenshots of the window go to test-artifacts/.
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QListWidget>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>

#include "core/engine/volume_stage.h"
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

// Stands in for the fablet runtime: a fablet object is printed in the
// material its `light` uniform names. It records the builds it was given,
// so a test can tell which fablet text the preview used.
struct RecordingRuntime {
  std::shared_ptr<std::vector<std::string>> sources = std::make_shared<std::vector<std::string>>();

  ui::FabletRuntime runtime() const {
    return [sources = sources](const ui::FabletBuilds& builds) {
      for (const auto& [path, build] : builds) sources->push_back(build->source);
      return engine::StageFactory([](const world::FabWorld& w, const world::Object& o,
                                     std::optional<int> materialId) -> std::unique_ptr<engine::VolumeStage> {
        if (!o.fablet) return engine::makeConstantStage(w, o, materialId);
        const int light = o.fablet->uniforms.at("light").get<int>();
        return std::make_unique<engine::ConstantMaterialStage>(engine::MaterialSlot(w.printer.slotOf(light)));
      });
    };
  }
};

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

int countSlot(const ui::SliceResult& slice, int slot) {
  return int(std::count(slice.slots.begin(), slice.slots.end(), std::uint8_t(slot)));
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // keep the user's QSettings out of it
    qputenv("OPENFAB_STUDIO_NO_DIALOGS", "1");
  }

  // The built-in sample: the red core has priority over the bunny. Giving it
  // a lower priority than the bunny hands its voxels to the bunny, which the
  // slice view must show at once.
  void priorityEditChangesSlicePixels() {
    MainWindow window;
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

  // A uniform edit in the World panel reaches the fablet stage and the
  // slice; the hover readout names the voxel's material and mixture.
  void uniformEditChangesSlicePixels() {
    RecordingRuntime runtime;
    MainWindow window(runtime.runtime());
    QVERIFY(showWithWorld(window, kData + "marble-cube.fab"));
    QVERIFY(waitForSlice(window, 0));
    const auto before = window.shownSlice();
    QVERIFY(countSlot(*before, 1) > 100);  // "light"
    const QImage beforePixels = window.sliceView()->grabFramebuffer();

    QMouseEvent move(QEvent::MouseMove, QPointF(window.sliceView()->width() / 2.0, window.sliceView()->height() / 2.0),
                     window.sliceView()->mapToGlobal(QPointF(0, 0)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(window.sliceView(), &move);
    QVERIFY2(window.hoverText().contains("voxel (") && window.hoverText().contains("mixture"),
             qPrintable(window.hoverText()));

    window.worldPanel()->selectObject(0);
    auto* light = qobject_cast<QDoubleSpinBox*>(window.worldPanel()->editor("uniform:light[0]"));
    QVERIFY(light);
    light->setValue(3);  // the red material
    const auto after = nextSlice(window, before);
    QVERIFY(after != before);
    QCOMPARE(countSlot(*after, 1), 0);
    QVERIFY(countSlot(*after, 3) > countSlot(*before, 3));
    QVERIFY(differingPixels(beforePixels, window.sliceView()->grabFramebuffer()) > 500);
  }

  // Breaking the fablet underlines the error at its line, lists it in the
  // problems list (activating the entry jumps there), and keeps the last
  // good build and slice; fixing it rebuilds and refreshes the slice.
  void invalidFabletShowsDiagnosticAndKeepsLastGoodSlice() {
    RecordingRuntime runtime;
    MainWindow window(runtime.runtime());
    QVERIFY(showWithWorld(window, kData + "marble-cube.fab"));
    ui::FabletEditor& editor = *window.fabletEditor();
    QVERIFY(editor.path().endsWith("marble.ofl"));
    QVERIFY(QTest::qWaitFor([&] { return editor.lastGoodBuild() != nullptr; }, kSliceTimeoutMs));
    QVERIFY(QTest::qWaitFor([&] { return !runtime.sources->empty(); }, kSliceTimeoutMs));
    QVERIFY(waitForSlice(window, 0));
    const auto goodBuild = editor.lastGoodBuild();
    const auto goodSlice = window.shownSlice();
    const QImage goodPixels = window.sliceView()->grabFramebuffer();
    const std::size_t runtimeCalls = runtime.sources->size();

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
    QCOMPARE(window.shownSlice(), goodSlice);
    QCOMPARE(runtime.sources->size(), runtimeCalls);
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
    QVERIFY(runtime.sources->size() > runtimeCalls);
  }

  // One-click export with a printer profile, from the UI: progress, then
  // the export folder with its manifest.
  void exportRunsFromUi() {
    MainWindow window;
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
