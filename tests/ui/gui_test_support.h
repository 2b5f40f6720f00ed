#pragma once
// Helpers shared by the Studio GUI tests: the OpenGL format VTK needs must
// be the default before QApplication exists, and screenshots are written
// where a person can look at them after the run.
#include <QDir>
#include <QImage>
#include <QString>
#include <QSurfaceFormat>
#include <QWidget>

#include "ui/vtk/vtk_view_widget.h"

namespace openfab::ui::test {

// Installs the VTK surface format; call from main before QApplication.
inline void prepareOpenGL() { QSurfaceFormat::setDefaultFormat(VtkViewWidget::requiredFormat()); }

// Saves a screenshot of `widget` (including its OpenGL children) as
// test-artifacts/<name>.png and returns the path.
inline QString saveScreenshot(QWidget& widget, const QString& name) {
  QDir().mkpath(OPENFAB_TEST_ARTIFACTS);
  const QString path = QString(OPENFAB_TEST_ARTIFACTS) + "/" + name + ".png";
  widget.grab().save(path);
  return path;
}

// Number of pixels that differ between two images of the same size.
inline int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  const QImage ca = a.convertToFormat(QImage::Format_RGB32);
  const QImage cb = b.convertToFormat(QImage::Format_RGB32);
  int count = 0;
  for (int y = 0; y < ca.height(); ++y)
    for (int x = 0; x < ca.width(); ++x) count += ca.pixel(x, y) != cb.pixel(x, y);
  return count;
}

}  // namespace openfab::ui::test

// QTEST_MAIN with the OpenGL format installed first.
#define OPENFAB_GUI_TEST_MAIN(TestClass)            \
  int main(int argc, char** argv) {                 \
    openfab::ui::test::prepareOpenGL();             \
    QApplication app(argc, argv);                   \
    TestClass test;                                 \
    return QTest::qExec(&test, argc, argv);         \
  }
