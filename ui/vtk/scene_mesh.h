#pragma once
// What the 3D world view draws: triangle meshes already placed in build
// volume millimetres, each with the display colour of its material.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace openfab::ui {

struct SceneMesh {
  std::string name;
  std::vector<float> positions;          // x, y, z per vertex, millimetres
  std::vector<std::uint32_t> triangles;  // three vertex indices per triangle
  std::array<std::uint8_t, 3> rgb{200, 200, 200};
};

}  // namespace openfab::ui
