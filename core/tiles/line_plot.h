#pragma once
// A small line chart written as PNG (core/image draws lines and text):
// the plots of the tile report and of the evaluation.
#include <filesystem>
#include <string>
#include <vector>

namespace openfab::tiles {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  bool logY = false;
  std::vector<PlotSeries> series;
  // Throws InputError naming the path if it cannot be written.
  void writePng(const std::filesystem::path& path, int width = 900, int height = 600) const;
};

}  // namespace openfab::tiles
