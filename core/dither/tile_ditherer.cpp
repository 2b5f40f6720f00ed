#include "core/dither/tile_ditherer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "core/common/error.h"
#include "core/tiles/tile_library.h"

namespace openfab::dither {
namespace {

tiles::TileDiffusion diffusionNamed(const std::string& name, const std::string& where) {
  const auto& names = world::TileDitherSettings::kDiffusions;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(where, "field 'diffusion': unknown '" + name + "'");
  return static_cast<tiles::TileDiffusion>(it - names.begin());
}

// What a voxel is to the tiles: its modulus (> 0) when its mixture holds
// only the soft and hard materials, 0 when void, -1 for other materials.
double elementModulus(const engine::MixtureGrid& mixtures, std::size_t v, const TileDitherSpec& spec) {
  const auto materials = mixtures.materials(v);
  if (materials.empty()) return 0;
  const auto quantities = mixtures.quantities(v);
  double hardShare = 0;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (materials[i] == spec.hardSlot)
      hardShare += quantities[i];
    else if (materials[i] != spec.softSlot)
      return -1;
  }
  return spec.softModulus + std::min(hardShare, 1.0) * (spec.hardModulus - spec.softModulus);
}

}  // namespace

TileDitherSpec TileDitherSpec::fromWorld(const world::FabWorld& world) {
  const std::string where = (world.file.empty() ? std::string("fab world") : world.file.string()) + ": render.tiles";
  if (!world.render.tiles)
    throw InputError(where, "the tiles ditherer needs render.tiles (library, soft and hard materials)");
  const world::TileDitherSettings& settings = *world.render.tiles;
  const tiles::TileLibrary library = tiles::TileLibrary::load(settings.library);
  const int level = settings.level.value_or(int(library.levels.size()) - 1);
  if (level >= int(library.levels.size()))
    throw InputError(where, "field 'level': " + std::to_string(level) + " is beyond the library's highest level " +
                                std::to_string(library.levels.size() - 1) + " (" + settings.library.string() + ")");
  TileDitherSpec spec;
  spec.patterns = library.levels[level];
  spec.softModulus = library.options.soft;
  spec.hardModulus = library.options.hard;
  spec.softSlot = engine::MaterialSlot(world.printer.slotOf(settings.softMaterialId));
  spec.hardSlot = engine::MaterialSlot(world.printer.slotOf(settings.hardMaterialId));
  spec.diffusion = diffusionNamed(settings.diffusion, where);
  spec.loadAxis = settings.loadAxis.value_or(-1);
  // A graded object of the same pair must mean the same moduli by its hard
  // share, or the tiles would print another part than the one designed.
  for (const auto& o : world.objects) {
    if (!o.graded || o.graded->softMaterialId != settings.softMaterialId ||
        o.graded->hardMaterialId != settings.hardMaterialId || !o.graded->field.is_object())
      continue;
    for (auto [key, modulus] : {std::pair{"soft", spec.softModulus}, {"hard", spec.hardModulus}}) {
      const auto it = o.graded->field.find(key);
      if (it != o.graded->field.end() && it->is_number() &&
          std::abs(it->get<double>() - modulus) > 1e-6 * std::abs(modulus))
        throw InputError(where, std::string("the library's ") + key + " modulus " + std::to_string(modulus) +
                                    " Pa differs from object '" + o.name + "' field's " + std::to_string(it->get<double>()) +
                                    " Pa (" + settings.library.string() + ")");
    }
  }
  return spec;
}

TileDitherer::TileDitherer(TileDitherSpec spec) : spec_(std::move(spec)) {
  if (spec_.patterns.empty()) throw std::invalid_argument("TileDitherer: empty library level");
  side_ = spec_.patterns.front().side;
  depth_ = spec_.patterns.front().depth();
}

std::size_t TileDitherer::bytesFor(const SlabShape& shape) const {
  // Held once for the print, however many layers a slab has.
  const int tx = (shape.nx + side_ - 1) / side_, ty = (shape.ny + side_ - 1) / side_;
  return std::size_t(tx) * ty * (sizeof(double) + 2 * sizeof(std::uint32_t)) + tiles::TileChooser::bytesFor(tx, ty);
}

void TileDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                              std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  if (mixtures.voxelCount() != layer * shape.nz || slots.size() != layer * shape.nz)
    throw std::invalid_argument("ditherSlab: grid, shape and output sizes differ");
  const int tx = (shape.nx + side_ - 1) / side_, ty = (shape.ny + side_ - 1) / side_;
  if (!chooser_ || tx != tilesX_ || ty != tilesY_) {
    tilesX_ = tx, tilesY_ = ty;
    chooser_.emplace(spec_.patterns, spec_.diffusion, spec_.loadAxis, tx, ty);
    target_.resize(std::size_t(tx) * ty);
    count_.resize(target_.size());
    choice_.resize(target_.size());
    nextLayer_ = -1;
  }
  for (int z = 0; z < shape.nz;) {
    const long long global = shape.firstLayer + z;
    if (global % depth_ != 0 && global == nextLayer_)
      throw std::logic_error("TileDitherer: a slab starts inside a layer of 3D tiles");
    // A tile layer that does not follow the last one starts a new chain.
    if (global != nextLayer_) chooser_->restart();
    const int z1 = int(std::min<long long>(shape.nz, (global / depth_ + 1) * depth_ - shape.firstLayer));
    ditherTileLayer(mixtures, shape, z, z1, slots);
    nextLayer_ = shape.firstLayer + z1;
    z = z1;
  }
}

void TileDitherer::ditherTileLayer(const engine::MixtureGrid& mixtures, const SlabShape& shape, int z0, int z1,
                                   std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  const int s = side_;
  // Each tile row's voxels are visited by one task in a fixed order, so the
  // sums are the same at any thread count.
  auto forTileRows = [&](auto&& visit) {
    tbb::parallel_for(0, tilesY_, [&](int j) {
      for (int z = z0; z < z1; ++z)
        for (int y = j * s; y < std::min(j * s + s, shape.ny); ++y) {
          const std::size_t row = z * layer + std::size_t(y) * shape.nx;
          for (int x = 0; x < shape.nx; ++x) visit(row + x, std::size_t(j) * tilesX_ + x / s, x, y, z);
        }
    });
  };
  std::fill(target_.begin(), target_.end(), 0.0);
  std::fill(count_.begin(), count_.end(), 0u);
  forTileRows([&](std::size_t v, std::size_t t, int, int, int) {
    if (const double e = elementModulus(mixtures, v, spec_); e > 0) target_[t] += e, ++count_[t];
  });
  for (std::size_t t = 0; t < target_.size(); ++t) target_[t] = count_[t] ? target_[t] / count_[t] : 0;
  chooser_->chooseLayer(target_, choice_);
  forTileRows([&](std::size_t v, std::size_t t, int x, int y, int z) {
    const double e = elementModulus(mixtures, v, spec_);
    if (e < 0) {
      slots[v] = largestShare(mixtures, v);
      return;
    }
    if (e == 0) {
      slots[v] = 0;
      return;
    }
    const int cell = spec_.patterns[choice_[t]].at(x % s, y % s, int((shape.firstLayer + z) % depth_));
    engine::MaterialSlot slot = cell ? spec_.hardSlot : spec_.softSlot;
    // Only the voxel's own materials: a pure voxel keeps its material.
    if (const auto materials = mixtures.materials(v); materials.size() == 1) slot = materials[0];
    slots[v] = slot;
  });
}

}  // namespace openfab::dither
