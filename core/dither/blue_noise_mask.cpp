#include "core/dither/blue_noise_mask.h"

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

// Gaussian "energy" of the ones of a binary pattern on the torus.
class EnergyField {
 public:
  explicit EnergyField(int size) : size_(size), energy_(std::size_t(size) * size * size, 0.0) {
    for (int dz = -kRadius; dz <= kRadius; ++dz)
      for (int dy = -kRadius; dy <= kRadius; ++dy)
        for (int dx = -kRadius; dx <= kRadius; ++dx)
          taps_.push_back({dx, dy, dz, std::exp(-(dx * dx + dy * dy + dz * dz) / (2 * kSigma * kSigma))});
  }
  // Adds (sign +1) or removes (-1) a one at cell i.
  void toggle(std::size_t i, double sign) {
    const int m = size_ - 1;
    const int x = int(i % size_), y = int((i / size_) % size_), z = int(i / (std::size_t(size_) * size_));
    for (const Tap& t : taps_)
      energy_[(std::size_t((z + t.dz) & m) * size_ + ((y + t.dy) & m)) * size_ + ((x + t.dx) & m)] += sign * t.w;
  }
  // Tightest cluster: the one with the highest energy. Largest void: the
  // zero with the lowest. First index wins ties.
  std::size_t extreme(const std::vector<char>& bits, char wanted, bool highest) const {
    std::size_t best = 0;
    bool found = false;
    for (std::size_t i = 0; i < energy_.size(); ++i) {
      if (bits[i] != wanted) continue;
      if (!found || (highest ? energy_[i] > energy_[best] : energy_[i] < energy_[best])) best = i, found = true;
    }
    return best;
  }

 private:
  struct Tap {
    int dx, dy, dz;
    double w;
  };
  int size_;
  std::vector<Tap> taps_;
  std::vector<double> energy_;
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
  std::vector<char> initial(n, 0);
  EnergyField field(size);
  std::mt19937 rng(20130721u);
  for (std::size_t placed = 0; placed < n / 10;) {
    const std::size_t i = rng() % n;
    if (!initial[i]) initial[i] = 1, field.toggle(i, 1), ++placed;
  }
  // Relax: move the tightest cluster into the largest void until stable.
  for (std::size_t iter = 0; iter < n; ++iter) {
    const std::size_t cluster = field.extreme(initial, 1, true);
    initial[cluster] = 0;
    field.toggle(cluster, -1);
    const std::size_t hole = field.extreme(initial, 0, false);
    initial[hole] = 1;
    field.toggle(hole, 1);
    if (hole == cluster) break;
  }
  const std::size_t ones = n / 10;
  std::vector<std::uint32_t> rank(n, 0);
  // Phase 1: remove tightest clusters; ranks below the initial count.
  {
    std::vector<char> bits = initial;
    EnergyField e = field;
    for (std::size_t r = ones; r-- > 0;) {
      const std::size_t c = e.extreme(bits, 1, true);
      bits[c] = 0, e.toggle(c, -1), rank[c] = std::uint32_t(r);
    }
  }
  // Phases 2 and 3: fill largest voids. With a kernel of constant sum the
  // tightest cluster of zeros (Ulichney's phase 3) is the largest void of
  // ones, so one loop covers both.
  std::vector<char> bits = initial;
  for (std::size_t r = ones; r < n; ++r) {
    const std::size_t h = field.extreme(bits, 0, false);
    bits[h] = 1, field.toggle(h, 1), rank[h] = std::uint32_t(r);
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
