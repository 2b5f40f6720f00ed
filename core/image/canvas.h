#pragma once
// A picture as a list of drawing operations on an RGB canvas (lines,
// boxes, text), drawn only when it is written (image_file.h): plain data,
// so it crosses into the image plugin without handles.
#include <string>
#include <utility>
#include <vector>

namespace openfab::image {

struct Rgb {
  float r = 0, g = 0, b = 0;  // 0..1
};

struct DrawOp {
  enum class Kind { Line, Box, FilledBox, Text } kind = Kind::Line;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // Text: x0, y0 is the baseline's start
  Rgb colour;
  int textSize = 0;  // pixels
  std::string text;
};

struct Canvas {
  int width = 0, height = 0;
  Rgb background{1, 1, 1};
  std::vector<DrawOp> ops;

  void line(int x0, int y0, int x1, int y1, Rgb c) { ops.push_back({DrawOp::Kind::Line, x0, y0, x1, y1, c, 0, {}}); }
  void box(int x0, int y0, int x1, int y1, Rgb c, bool filled = false) {
    ops.push_back({filled ? DrawOp::Kind::FilledBox : DrawOp::Kind::Box, x0, y0, x1, y1, c, 0, {}});
  }
  // In DejaVu Sans (Debian package fonts-dejavu-core).
  void text(int x, int y, std::string s, int size, Rgb c) {
    ops.push_back({DrawOp::Kind::Text, x, y, 0, 0, c, size, std::move(s)});
  }
};

}  // namespace openfab::image
