#include "ui/preview/slice_images.h"

namespace openfab::ui {
namespace {

constexpr std::uint8_t kRestingRgb[3] = {150, 150, 160};
constexpr std::uint8_t kOverhangRgb[3] = {235, 60, 50};

void put(std::vector<std::uint8_t>& rgb, std::size_t i, const std::uint8_t* c) {
  rgb[3 * i] = c[0];
  rgb[3 * i + 1] = c[1];
  rgb[3 * i + 2] = c[2];
}

// Palette slot of the printer's support material; 0 when it has none.
int supportSlot(const SliceResult& slice) {
  return slice.printer.supportMaterialId ? slice.printer.slotOf(*slice.printer.supportMaterialId) : 0;
}

// Classifies every voxel, calling visit(i, kind) with kind 0 = void,
// 1 = resting model, 2 = overhang, 3 = support material.
template <typename Visit>
void classify(const SliceResult& slice, const SliceResult* below, Visit&& visit) {
  const int support = supportSlot(slice);
  // Only a layer of the same window can be compared voxel by voxel; the
  // window is the whole print's, so it always matches within one world.
  const bool comparable = below && below->width == slice.width && below->height == slice.height &&
                          below->slots.size() == slice.slots.size();
  for (std::size_t i = 0; i < slice.slots.size(); ++i) {
    const int s = slice.slots[i];
    if (s == 0) {
      visit(i, 0);
    } else if (support != 0 && s == support) {
      visit(i, 3);
    } else {
      const bool resting = !comparable || below->slots[i] != 0;
      visit(i, resting ? 1 : 2);
    }
  }
}

}  // namespace

std::vector<std::uint8_t> paletteImage(const SliceResult& slice) {
  std::vector<std::uint8_t> rgb(slice.slots.size() * 3);
  for (std::size_t i = 0; i < slice.slots.size(); ++i) {
    const int s = slice.slots[i];
    if (s == 0 || s > int(slice.printer.materials.size())) {
      put(rgb, i, kVoidRgb);
    } else {
      const world::Rgb c = slice.printer.material(s).color;
      const std::uint8_t col[3] = {c.r, c.g, c.b};
      put(rgb, i, col);
    }
  }
  return rgb;
}

std::vector<std::uint8_t> supportImage(const SliceResult& slice, const SliceResult* below) {
  std::vector<std::uint8_t> rgb(slice.slots.size() * 3);
  const int support = supportSlot(slice);
  std::uint8_t supportRgb[3] = {240, 200, 60};
  if (support != 0) {
    const world::Rgb c = slice.printer.material(support).color;
    supportRgb[0] = c.r, supportRgb[1] = c.g, supportRgb[2] = c.b;
  }
  classify(slice, below, [&](std::size_t i, int kind) {
    put(rgb, i, kind == 0 ? kVoidRgb : kind == 1 ? kRestingRgb : kind == 2 ? kOverhangRgb : supportRgb);
  });
  return rgb;
}

}  // namespace openfab::ui
