#pragma once
// A random texture with its Box, Min and Max pyramids in one texel array,
// and random interval queries over it; shared by the CPU and GPU tests of
// textureBounds / ofl_texture_bounds.
#include <random>
#include <vector>

#include "core/gpu/reference/texture.h"
#include "core/gpu/texture_pyramid.h"

namespace openfab::gpu::test {

struct BoundsQuery {
  glm::vec2 uvLo, uvHi;
  float maxLod;
};

class BoundsFixture {
 public:
  BoundsFixture(std::uint32_t width, std::uint32_t height, reference::Wrap wrap) : wrap_(wrap) {
    std::mt19937 rng(width * 131 + height);
    std::vector<std::uint32_t> level0(std::size_t(width) * height);
    for (auto& t : level0) t = rng();
    const TexturePyramid box = buildTexturePyramid("box", width, height, 1, level0);
    const TexturePyramid lo = buildTexturePyramid("min", width, height, 1, level0, PyramidFilter::Min);
    const TexturePyramid hi = buildTexturePyramid("max", width, height, 1, level0, PyramidFilter::Max);
    texels_ = box.texels;
    minBase_ = std::uint32_t(texels_.size());
    texels_.insert(texels_.end(), lo.texels.begin(), lo.texels.end());
    maxBase_ = std::uint32_t(texels_.size());
    texels_.insert(texels_.end(), hi.texels.begin(), hi.texels.end());
    width_ = width;
    height_ = height;
    levels_ = box.levels;
  }

  const std::vector<std::uint32_t>& texels() const { return texels_; }
  reference::Texture texture() const { return {texels_, 0, width_, height_, 1, levels_, wrap_}; }
  reference::TextureBounds bounds() const {
    return {texels_, minBase_, maxBase_, width_, height_, levels_, wrap_};
  }
  std::uint32_t minBase() const { return minBase_; }
  std::uint32_t maxBase() const { return maxBase_; }
  std::uint32_t levels() const { return levels_; }

  // Boxes from a texel wide to most of the texture, some across the edges.
  std::vector<BoundsQuery> queries(int count) const {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> corner(-2.0f, 2.0f), extent(0.0f, 0.6f), lod(0.0f, 4.0f);
    std::vector<BoundsQuery> out;
    for (int i = 0; i < count; ++i) {
      const glm::vec2 lo(corner(rng), corner(rng));
      const float e = i % 3 == 0 ? extent(rng) : extent(rng) * 0.05f;
      out.push_back({lo, lo + glm::vec2(e, e * 0.7f), i % 4 == 0 ? 0.0f : lod(rng)});
    }
    return out;
  }

 private:
  reference::Wrap wrap_;
  std::vector<std::uint32_t> texels_;
  std::uint32_t minBase_ = 0, maxBase_ = 0, width_ = 0, height_ = 0, levels_ = 0;
};

}  // namespace openfab::gpu::test
