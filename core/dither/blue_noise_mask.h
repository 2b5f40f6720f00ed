#pragma once
// A 3D blue-noise threshold mask made by Ulichney's void-and-cluster method
// on a torus, so it tiles the print seamlessly. Generating the default
// 32^3 mask takes about 2 s on a loaded 2-core machine (bench/dither), so it is made
// once per process and cached on disk, keyed by size and format version.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace openfab::dither {

class BlueNoiseMask {
 public:
  // Runs void-and-cluster; deterministic (fixed seed, fixed tie-breaking).
  static BlueNoiseMask generate(int size);
  // Reads `path` if it holds a valid mask of `size`; nullopt otherwise.
  static std::optional<BlueNoiseMask> read(const std::filesystem::path& path, int size);
  // Writes atomically; throws InputError naming the path on failure.
  void write(const std::filesystem::path& path) const;

  int size() const { return size_; }
  // Rank of cell (x,y,z) in 0..size^3-1, coordinates wrapped.
  std::uint32_t rank(int x, int y, int z) const { return ranks_[index(x, y, z)]; }
  // Threshold in (0, 1): (rank + 0.5) / size^3.
  float threshold(int x, int y, int z) const { return thresholds_[index(x, y, z)]; }
  const std::vector<std::uint32_t>& ranks() const { return ranks_; }

 private:
  BlueNoiseMask(int size, std::vector<std::uint32_t> ranks);
  std::size_t index(int x, int y, int z) const {
    const int m = size_ - 1;  // size is a power of two
    return (std::size_t(z & m) * size_ + (y & m)) * size_ + (x & m);
  }

  int size_;
  std::vector<std::uint32_t> ranks_;
  std::vector<float> thresholds_;
};

// The process-wide 32^3 mask: read from the cache folder if present and
// valid, else generated and stored there. The folder is $OPENFAB_CACHE_DIR,
// else $XDG_CACHE_HOME/openfab, else ~/.cache/openfab; a cache that cannot
// be written is skipped, never an error.
const BlueNoiseMask& sharedBlueNoiseMask();
std::filesystem::path blueNoiseCacheDir();

}  // namespace openfab::dither
