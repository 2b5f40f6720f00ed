// Optional third-party check: PrusaSlicer (Debian's prusa-slicer, not in the
// mandatory package list) slices the exported STL and 3MF from its command
// line. Skipped where it is not installed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/export/surface_mesh_sink.h"
#include "export_test_support.h"
#include "synthetic_print.h"

namespace openfab::exporter {
namespace {

bool slices(const std::filesystem::path& model, const std::filesystem::path& gcode) {
  const std::string command = std::string(PRUSA_SLICER_EXECUTABLE) + " --export-gcode '" + model.string() +
                              "' --output '" + gcode.string() + "' > '" + gcode.string() + ".log' 2>&1";
  return std::system(command.c_str()) == 0;
}

TEST(PrusaSlicer, SlicesTheExportedStlAnd3mf) {
  if (std::string(PRUSA_SLICER_EXECUTABLE).empty()) GTEST_SKIP() << "prusa-slicer is not installed";
  const auto dir = testing::scratchFolder("prusa");
  // 0.5 mm voxels: a part of about 2 x 1 x 1 cm, large enough to slice.
  auto print = testing::makeTwoMaterialPrint(24);
  print.info.printer.dpiX = print.info.printer.dpiY = 50.8;
  print.info.printer.layerThicknessMm = 0.5;
  SurfaceMeshSink sink({dir, false, "test"}, 0);
  testing::feed(sink, print, 8);
  for (const char* model : {"part_m1_Red.stl", "part.3mf"}) {
    const auto gcode = dir / (std::string(model) + ".gcode");
    EXPECT_TRUE(slices(dir / model, gcode)) << model << ": see " << gcode.string() << ".log";
    const auto text = testing::readBytes(gcode);
    EXPECT_NE(std::string(text.begin(), text.end()).find("G1 "), std::string::npos) << model;
  }
}

}  // namespace
}  // namespace openfab::exporter
