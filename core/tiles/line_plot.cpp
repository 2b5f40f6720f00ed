#include "core/tiles/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/error.h"
#include "core/image/image_file.h"

namespace openfab::tiles {
namespace {

constexpr image::Rgb kPalette[] = {{0, 0, 0},       {0.85f, 0.1f, 0.1f}, {0.1f, 0.4f, 0.85f}, {0.1f, 0.6f, 0.2f},
                                    {0.8f, 0.5f, 0}, {0.5f, 0.2f, 0.7f},  {0, 0.6f, 0.6f},    {0.5f, 0.5f, 0.5f}};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

void LinePlot::writePng(const std::filesystem::path& path, int width, int height) const {
  image::Canvas img{width, height, {1, 1, 1}, {}};
  const image::Rgb grey{0.8f, 0.8f, 0.8f}, black{0, 0, 0};
  const int left = 90, right = width - 230, top = 50, bottom = height - 60;
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  auto ty = [&](double v) { return logY ? std::log10(v) : v; };
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (logY && !(s.y[i] > 0)) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i])), y1 = std::max(y1, ty(s.y[i]));
    }
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto px = [&](double x) { return left + int((x - x0) / (x1 - x0) * (right - left)); };
  auto py = [&](double y) { return bottom - int((ty(y) - y0) / (y1 - y0) * (bottom - top)); };
  // Grid and tick labels (5 divisions per axis).
  for (int i = 0; i <= 5; ++i) {
    const int gx = left + i * (right - left) / 5, gy = bottom - i * (bottom - top) / 5;
    img.line(gx, top, gx, bottom, grey);
    img.line(left, gy, right, gy, grey);
    img.text(gx - 15, bottom + 20, number(x0 + i * (x1 - x0) / 5), 14, black);
    const double yv = y0 + i * (y1 - y0) / 5;
    img.text(5, gy + 5, number(logY ? std::pow(10, yv) : yv), 14, black);
  }
  img.box(left, top, right, bottom, black);
  img.text(left, 30, title, 20, black);
  img.text((left + right) / 2 - 60, height - 12, xLabel, 16, black);
  img.text(5, top - 10, yLabel, 14, black);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const image::Rgb c = kPalette[k % std::size(kPalette)];
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i)
      if (!logY || (s.y[i] > 0 && s.y[i + 1] > 0)) img.line(px(s.x[i]), py(s.y[i]), px(s.x[i + 1]), py(s.y[i + 1]), c);
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (!logY || s.y[i] > 0) img.box(px(s.x[i]) - 2, py(s.y[i]) - 2, px(s.x[i]) + 2, py(s.y[i]) + 2, c, true);
    const int ly = top + 10 + int(k) * 22;
    img.box(right + 15, ly - 8, right + 35, ly + 2, c, true);
    img.text(right + 42, ly + 3, s.name, 14, black);
  }
  try {
    image::writePng(path, img);
  } catch (const image::ImageError& e) {
    throw InputError(path.string(), std::string("cannot write plot: ") + e.what());
  }
}

}  // namespace openfab::tiles
