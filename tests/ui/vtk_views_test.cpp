// The VTK bridge draws into the Qt widget: a slice image shows its palette
// colours, hovering reports voxel coordinates, and the 3D world view draws
// meshes over the background.
#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include "tests/ui/gui_test_support.h"
#include "ui/vtk/slice_image_view.h"
#include "ui/vtk/world_view.h"

using openfab::ui::SceneMesh;
using openfab::ui::SliceImageView;
using openfab::ui::WorldView;

namespace {

// A width x height image: left half red, right half blue.
std::vector<std::uint8_t> halfRedHalfBlue(int width, int height) {
  std::vector<std::uint8_t> rgb(std::size_t(width) * height * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &rgb[(std::size_t(y) * width + x) * 3];
      p[0] = x < width / 2 ? 255 : 0;
      p[2] = x < width / 2 ? 0 : 255;
    }
  return rgb;
}

}  // namespace

class VtkViewsTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void sliceImageShowsPaletteColours() {
    SliceImageView view;
    view.resize(400, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setImage(40, 40, halfRedHalfBlue(40, 40));
    const QImage frame = view.grabFramebuffer();
    const QColor left = frame.pixelColor(frame.width() / 4, frame.height() / 2);
    const QColor right = frame.pixelColor(3 * frame.width() / 4, frame.height() / 2);
    QCOMPARE(left, QColor(255, 0, 0));
    QCOMPARE(right, QColor(0, 0, 255));
  }

  void hoverReportsVoxelUnderPointer() {
    SliceImageView view;
    view.resize(400, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setImage(40, 40, halfRedHalfBlue(40, 40));
    view.grabFramebuffer();
    QSignalSpy spy(&view, &SliceImageView::voxelHovered);
    // The pointer moves through the window's QPA events, the path real
    // motion takes. QTest's widget overload instead warps the X cursor,
    // which makes no motion event when the cursor is already there and
    // once made none at all in CI.
    QWindow* window = view.windowHandle();
    // The fitted image spans the square view; its centre is voxel (20, 20)
    // give or take the half-voxel border, and y grows upwards.
    QTest::mouseMove(window, QPoint(200, 200));
    QTRY_VERIFY(spy.count() > 0);
    const int x = spy.last().at(0).toInt(), y = spy.last().at(1).toInt();
    QVERIFY2(std::abs(x - 20) <= 1 && std::abs(y - 20) <= 1, qPrintable(QString("%1,%2").arg(x).arg(y)));
    QTest::mouseMove(window, QPoint(200, 30));
    QTRY_VERIFY(spy.last().at(1).toInt() > 30);
  }

  void worldViewDrawsMeshes() {
    WorldView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setBuildVolume({100, 100, 100});
    const QImage empty = view.grabFramebuffer();
    SceneMesh cube;
    cube.rgb = {255, 200, 0};
    cube.positions = {20, 20, 0, 80, 20, 0, 80, 80, 0, 20, 80, 0,
                      20, 20, 60, 80, 20, 60, 80, 80, 60, 20, 80, 60};
    cube.triangles = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                      1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    view.setMeshes({&cube, 1}, false);
    const QImage withCube = view.grabFramebuffer();
    QVERIFY(openfab::ui::test::differingPixels(empty, withCube) > 1000);
    openfab::ui::test::saveScreenshot(view, "world_view_cube");
  }
};

OPENFAB_GUI_TEST_MAIN(VtkViewsTest)
#include "vtk_views_test.moc"
