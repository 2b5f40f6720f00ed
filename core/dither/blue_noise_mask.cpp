#include "core/dither/blue_noise_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"

namespace openfab::dither {
namespace {

constexpr char kMagic[4] = {'O', 'F', 'B', 'N'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr double kSigma = 1.5;  // Ulichney's recommended filter width
constexpr int kRadius = 3;      // 2*sigma: further taps change nothing visible

// The binary pattern of void-and-cluster with the Gaussian "energy" of its
// ones on the torus. Two tournament trees keep the tightest cluster (the
// one with the highest energy) and the largest void (the zero with the
// lowest) at their roots; a toggle changes (2*radius+1)^3 energies and
// updates their leaves, so each step costs ~343 log n instead of a scan of
// all n cells (which made a 32^3 mask take ~10 s instead of a fraction).
// Ties go to the lower index, as a left-to-right scan would.
class VoidAndCluster {
 public:
  explicit VoidAndCluster(int size)
      : size_(size), n_(std::size_t(size) * size * size), bits_(n_, 0), energy_(n_, 0.0),
        cluster_(2 * n_), hole_(2 * n_) {
    for (int dz = -kRadius; dz <= kRadius; ++dz)
      for (int dy = -kRadius; dy <= kRadius; ++dy)
        for (int dx = -kRadius; dx <= kRadius; ++dx)
          taps_.push_back({dx, dy, dz, std::exp(-(dx * dx + dy * dy + dz * dz) / (2 * kSigma * kSigma))});
    for (std::size_t i = 0; i < n_; ++i) cluster_[n_ + i] = hole_[n_ + i] = std::uint32_t(i);
    for (std::size_t t = n_ - 1; t >= 1; --t) pull(t);
  }
  bool bit(std::size_t i) const { return bits_[i]; }
  std::size_t tightestCluster() const { return cluster_[1]; }
  std::size_t largestVoid() const { return hole_[1]; }
  void toggle(std::size_t i) {
    bits_[i] ^= 1;
    const double sign = bits_[i] ? 1 : -1;
    const int m = size_ - 1;
    const int x = int(i % size_), y = int((i / size_) % size_), z = int(i / (std::size_t(size_) * size_));
    dirty_.clear();
    for (const Tap& t : taps_) {
      const std::size_t j = (std::size_t((z + t.dz) & m) * size_ + ((y + t.dy) & m)) * size_ + ((x + t.dx) & m);
      energy_[j] += sign * t.w;
      dirty_.push_back(std::uint32_t((n_ + j) / 2));
    }
    // Pull each changed ancestor once per level: the taps' leaves come in
    // runs of 7 consecutive cells, so ancestors merge after a few levels.
    while (!dirty_.empty() && dirty_.front() >= 1) {
      std::sort(dirty_.begin(), dirty_.end());
      dirty_.erase(std::unique(dirty_.begin(), dirty_.end()), dirty_.end());
      for (std::uint32_t t : dirty_) pull(t);
      if (dirty_.front() == 1) break;
      for (std::uint32_t& t : dirty_) t /= 2;
    }
  }

 private:
  struct Tap {
    int dx, dy, dz;
    double w;
  };
  // Tree node t holds the best cell of its subtree; leaves are n_ + i.
  bool clusterBefore(std::uint32_t a, std::uint32_t b) const {
    if (bits_[a] != bits_[b]) return bits_[a];
    return bits_[a] && (energy_[a] > energy_[b] || (energy_[a] == energy_[b] && a < b));
  }
  bool holeBefore(std::uint32_t a, std::uint32_t b) const {
    if (bits_[a] != bits_[b]) return !bits_[a];
    return !bits_[a] && (energy_[a] < energy_[b] || (energy_[a] == energy_[b] && a < b));
  }
  void pull(std::size_t t) {
    const std::uint32_t cl = cluster_[2 * t], cr = cluster_[2 * t + 1], hl = hole_[2 * t], hr = hole_[2 * t + 1];
    cluster_[t] = clusterBefore(cr, cl) ? cr : cl;
    hole_[t] = holeBefore(hr, hl) ? hr : hl;
  }
  int size_;
  std::size_t n_;
  std::vector<char> bits_;
  std::vector<double> energy_;
  std::vector<std::uint32_t> cluster_, hole_;
  std::vector<Tap> taps_;
  std::vector<std::uint32_t> dirty_;  // tree nodes to pull after a toggle
};

}  // namespace

BlueNoiseMask::BlueNoiseMask(int size, std::vector<std::uint32_t> ranks)
    : size_(size), ranks_(std::move(ranks)), thresholds_(ranks_.size()) {
  for (std::size_t i = 0; i < ranks_.size(); ++i) thresholds_[i] = float((ranks_[i] + 0.5) / double(ranks_.size()));
}

BlueNoiseMask BlueNoiseMask::generate(int size) {
  if (size < 4 || (size & (size - 1)) != 0) throw std::invalid_argument("blue-noise mask size must be a power of two >= 4");
  const std::size_t n = std::size_t(size) * size * size;
  // Initial pattern: 10% ones at positions from a fixed-seed mt19937, whose
  // sequence the C++ standard fixes (unlike the distributions).
  VoidAndCluster pattern(size);
  std::mt19937 rng(20130721u);
  const std::size_t ones = n / 10;
  for (std::size_t placed = 0; placed < ones;) {
    const std::size_t i = rng() % n;
    if (!pattern.bit(i)) pattern.toggle(i), ++placed;
  }
  // Relax: move the tightest cluster into the largest void until stable.
  for (std::size_t iter = 0; iter < n; ++iter) {
    const std::size_t cluster = pattern.tightestCluster();
    pattern.toggle(cluster);
    const std::size_t hole = pattern.largestVoid();
    pattern.toggle(hole);
    if (hole == cluster) break;
  }
  std::vector<std::uint32_t> rank(n, 0);
  // Phase 1: remove tightest clusters; ranks below the initial count.
  {
    VoidAndCluster shrinking = pattern;
    for (std::size_t r = ones; r-- > 0;) {
      const std::size_t c = shrinking.tightestCluster();
      shrinking.toggle(c);
      rank[c] = std::uint32_t(r);
    }
  }
  // Phases 2 and 3: fill largest voids. With a kernel of constant sum the
  // tightest cluster of zeros (Ulichney's phase 3) is the largest void of
  // ones, so one loop covers both.
  for (std::size_t r = ones; r < n; ++r) {
    const std::size_t h = pattern.largestVoid();
    pattern.toggle(h);
    rank[h] = std::uint32_t(r);
  }
  return BlueNoiseMask(size, std::move(rank));
}

std::optional<BlueNoiseMask> BlueNoiseMask::read(const std::filesystem::path& path, int size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::size_t n = std::size_t(size) * size * size;
  char magic[4];
  std::uint32_t version = 0, storedSize = 0, crc = 0;
  in.read(magic, 4);
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&storedSize), 4);
  std::vector<std::uint32_t> ranks(n);
  in.read(reinterpret_cast<char*>(ranks.data()), std::streamsize(n * 4));
  in.read(reinterpret_cast<char*>(&crc), 4);
  if (!in || std::memcmp(magic, kMagic, 4) != 0 || version != kFormatVersion || storedSize != std::uint32_t(size))
    return std::nullopt;
  if (crc32Of({reinterpret_cast<const std::uint8_t*>(ranks.data()), n * 4}) != crc) return std::nullopt;
  // A valid mask is a permutation of 0..n-1.
  std::vector<char> seen(n, 0);
  for (std::uint32_t r : ranks) {
    if (r >= n || seen[r]) return std::nullopt;
    seen[r] = 1;
  }
  return BlueNoiseMask(size, std::move(ranks));
}

void BlueNoiseMask::write(const std::filesystem::path& path) const {
  std::vector<std::uint8_t> bytes(kMagic, kMagic + 4);
  auto put = [&](const void* p, std::size_t len) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + len);
  };
  const std::uint32_t size = std::uint32_t(size_);
  put(&kFormatVersion, 4);
  put(&size, 4);
  put(ranks_.data(), ranks_.size() * 4);
  const std::uint32_t crc = crc32Of({reinterpret_cast<const std::uint8_t*>(ranks_.data()), ranks_.size() * 4});
  put(&crc, 4);
  writeFileAtomically(path, bytes, Durable::no);
}

std::filesystem::path blueNoiseCacheDir() {
  if (const char* dir = std::getenv("OPENFAB_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "openfab";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "openfab";
  return {};
}

const BlueNoiseMask& sharedBlueNoiseMask() {
  static const BlueNoiseMask mask = [] {
    constexpr int kSize = 32;
    const std::filesystem::path dir = blueNoiseCacheDir();
    const std::filesystem::path file = dir / ("blue-noise-" + std::to_string(kSize) + "-v" +
                                              std::to_string(kFormatVersion) + ".bin");
    if (!dir.empty())
      if (auto cached = BlueNoiseMask::read(file, kSize)) return std::move(*cached);
    BlueNoiseMask made = BlueNoiseMask::generate(kSize);
    if (!dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      try {
        made.write(file);
      } catch (const InputError&) {
        // A read-only cache only costs the generation time next run.
      }
    }
    return made;
  }();
  return mask;
}

}  // namespace openfab::dither
