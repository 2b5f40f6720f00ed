// openfab-studio [WORLD.fab]: the OpenFab Studio desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

#include "ui/vtk/vtk_view_widget.h"
#include "ui/window/main_window.h"
#include "ui/window/system_status.h"

int main(int argc, char** argv) {
  // VTK needs its OpenGL format before any context exists.
  QSurfaceFormat::setDefaultFormat(openfab::ui::VtkViewWidget::requiredFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("OpenFab");
  QApplication::setApplicationName("OpenFab Studio");
  QApplication::setApplicationVersion("0.1.0");
  QApplication::setDesktopFileName("openfab-studio");

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "OpenFab Studio: edit fablets, preview the print slice by slice and export it to a printer.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("world", "The fab world (.fab) to open.", "[WORLD.fab]");
  parser.process(app);

  // Fablets run on the device the "compute/device" setting selects (the
  // best one when unset); the fablet runtime opens it on first use.
  openfab::ui::MainWindow window(openfab::ui::computeDeviceSelector());
  window.resize(1500, 900);
  window.show();
  const QStringList args = parser.positionalArguments();
  if (!args.isEmpty() && !window.openWorld(args.front())) return 2;
  return QApplication::exec();
}
