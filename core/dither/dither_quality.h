#pragma once
// Quality report of a dithered print, fed slab by slab in printer order
// alongside the ditherer: for each material the target fraction (sum of
// its quantities over the non-void voxels) against the achieved fraction
// (voxels that received it), and the local error, the mean absolute
// fraction error |target - achieved| / voxels over 8x8 windows of each
// layer and over 8x8x8 windows (aligned to x, y = 0 and to global layers
// that are multiples of 8; windows without material are skipped). Memory:
// one set of window sums per 8x8 column for the 8-layer band in progress.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dither/ditherer.h"
#include "core/dither/material_channels.h"

namespace openfab::dither {

class DitherQuality {
 public:
  static constexpr int kWindow = 8;

  void addSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape, std::span<const std::uint8_t> slots);
  // Flushes the last partial 8-layer band; call once after the last slab.
  void finish();

  struct Material {
    engine::MaterialSlot slot = 0;
    double targetFraction = 0, achievedFraction = 0;
    double localError2d = 0, localError3d = 0;  // mean over windows
  };
  std::vector<Material> materials() const;
  // {"voxels": n, "materials": [{"slot", "target", "achieved",
  //  "localError8x8", "localError8x8x8"}], "localError8x8": mean over
  //  materials, "localError8x8x8": ...}
  nlohmann::json toJson() const;
  // What its windows hold: a few bytes per 8 x 8 column of the print.
  std::size_t bytes() const;

 private:
  // Sums per window in whole units of engine::Shares (1/32768 of a
  // voxel): integers, exact however the voxels are split among threads.
  // 32 bits hold them, as a window holds at most 8^3 voxels (2^24 units);
  // at 12 inches the four arrays are 10 MB instead of 20.
  struct Windows {
    int channels = 0;
    std::vector<std::uint32_t> count;             // voxels per window
    std::vector<std::uint32_t> target, achieved;  // window * channels + channel
    void reset(std::size_t windows, int channels);
    void widen(int channels);
  };
  // Adds the windows' mean absolute errors per channel to sum/counted and
  // clears them.
  void flush(Windows& w, std::vector<double>& errorSum, std::vector<double>& windowsCounted);
  // Adds the voxels of one row, [first, end), to the layer's windows from
  // `window` on.
  void addRow(const engine::MixtureGrid& mixtures, std::span<const std::uint8_t> slots, std::size_t first,
              std::size_t end, std::size_t window);
  // Adds the layer's windows to the band's and to the print's totals.
  void addLayerToBand();
  void widenAll();

  MaterialChannels channels_;
  std::size_t voxels_ = 0;
  std::vector<std::uint64_t> target_, achieved_;  // per channel, in units
  std::vector<double> error2d_, windows2d_, error3d_, windows3d_;
  Windows layer_, band_;
  int nx_ = 0, ny_ = 0, band_index_ = -1;
};

}  // namespace openfab::dither
