#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <filesystem>
#include <fstream>

#include "core/tiles/mask_images.h"

namespace openfab::tiles {
namespace {

TEST(MaskImages, OneMaskPerMaterialWithBlocksThatTileTheSection) {
  const std::vector<std::uint8_t> slots = {1, 2, 0, 2, 2, 1};  // 3 x 2 voxels
  const MaskLayer layer{3, 2, slots};
  EXPECT_EQ(layerMaterials(layer), (std::vector<std::uint8_t>{1, 2}));
  const auto dir = std::filesystem::temp_directory_path();
  std::vector<OIIO::ImageBuf> masks;
  for (std::uint8_t slot : {1, 2}) {
    const auto png = maskPng(layer, slot, 4);
    const auto path = dir / ("openfab-mask-" + std::to_string(slot) + ".png");
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), png.size());
    masks.emplace_back(path.string());
    masks.back().read(0, 0, true, OIIO::TypeDesc::UINT8);
    std::filesystem::remove(path);
  }
  ASSERT_EQ(masks[0].spec().width, 12);
  ASSERT_EQ(masks[0].spec().height, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 12; ++x) {
      const std::uint8_t s = slots[(y / 4) * 3 + x / 4];
      float a = 0, b = 0;
      masks[0].getpixel(x, y, &a, 1);
      masks[1].getpixel(x, y, &b, 1);
      EXPECT_EQ(a > 0.5f, s == 1);
      EXPECT_EQ(b > 0.5f, s == 2);  // disjoint, union = non-void
    }
}

}  // namespace
}  // namespace openfab::tiles
