#include "core/fablet/fablet_runtime.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/fablet/fablet_surface_phase.h"
#include "core/fablet/fablet_volume_stage.h"
#include "core/fablet/kernel.h"
#include "core/fablet/texture_binding.h"
#include "core/material/standard_stages.h"
#include "core/openfl/distance_band.h"
#include "core/openfl/fablet_cache.h"
#include "core/openfl/uniform_binder.h"

namespace openfab::fablet {
namespace {

std::string readSource(const std::filesystem::path& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where + " fablet field 'file'", "cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The slot of each amount the volume kernel writes (openfl::abi::
// compositionWords): its Material uniforms in reflection's `materials`
// order, read from the packed uniforms the kernel sees; 0 (void) for the
// one word of a fablet without any.
std::vector<engine::MaterialSlot> compositionSlots(const nlohmann::json& reflection,
                                                   std::span<const std::uint8_t> uniforms) {
  std::vector<engine::MaterialSlot> slots;
  for (const auto& name : reflection.at("materials"))
    for (const auto& u : reflection.at("uniforms"))
      if (u.at("name") == name) {
        std::uint32_t slot = 0;
        std::memcpy(&slot, uniforms.data() + u.at("offset").get<std::size_t>(), sizeof slot);
        slots.push_back(static_cast<engine::MaterialSlot>(slot));
      }
  if (slots.empty()) slots.push_back(0);
  return slots;
}

}  // namespace

FabletRuntime::FabletRuntime(RuntimeOptions options) : options_(std::move(options)) {}

engine::StageFactory FabletRuntime::stageFactory(FabletOverrides overrides) {
  auto self = shared_from_this();
  return [self, overrides = std::move(overrides)](const world::FabWorld& world, const world::Object& object,
                                                  std::optional<int> materialId) -> std::unique_ptr<engine::VolumeStage> {
    if (!object.fablet) return material::makeStandardStage(world, object, materialId);
    return self->makeStage(world, object, overrides);
  };
}

std::shared_ptr<gpu::Device> FabletRuntime::device() {
  std::lock_guard lock(mutex_);
  if (!device_ && opening_.valid()) device_ = opening_.get();
  if (!device_) device_ = std::make_shared<gpu::Device>(options_.device);
  return device_;
}

void FabletRuntime::startAhead(const std::vector<std::filesystem::path>& fablets) {
  std::lock_guard lock(mutex_);
  if (!device_ && !opening_.valid())
    opening_ = std::async(std::launch::async, [selector = options_.device] { return std::make_shared<gpu::Device>(selector); });
  for (const std::filesystem::path& path : fablets)
    if (!ahead_.contains(path)) ahead_.emplace(path, std::async(std::launch::async, [this, path] { return compileFile(path); }));
}

void FabletRuntime::compileAhead(std::shared_ptr<const openfl::CompiledFablet> fablet) {
  auto compile = [this, fablet = std::move(fablet)] { compileKernels(device(), *fablet); };
  std::lock_guard lock(mutex_);
  std::erase_if(kernelsAhead_, [](const std::future<void>& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
  kernelsAhead_.push_back(std::async(std::launch::async, std::move(compile)));
}

std::shared_ptr<const openfl::CompiledFablet> FabletRuntime::compiled(const std::filesystem::path& path,
                                                                      const FabletOverrides& overrides) {
  if (auto it = overrides.find(path); it != overrides.end()) return it->second;
  std::shared_future<std::shared_ptr<const openfl::CompiledFablet>> ahead;
  {
    std::lock_guard lock(mutex_);
    if (auto it = ahead_.find(path); it != ahead_.end()) ahead = it->second;
  }
  if (ahead.valid()) return ahead.get();  // rethrows what compiling it threw
  return compileFile(path);
}

std::shared_ptr<const openfl::CompiledFablet> FabletRuntime::compileFile(const std::filesystem::path& path) {
  const std::string source = readSource(path, path.string());
  const std::string key = openfl::fabletContentHash(source, options_.compile);
  {
    std::lock_guard lock(mutex_);
    if (auto it = bySource_.find(key); it != bySource_.end()) return it->second;
  }
  auto fablet = std::make_shared<const openfl::CompiledFablet>(
      options_.cacheRoot.empty() ? openfl::compileFablet(source, path.string(), options_.compile)
                                 : openfl::compileCached(source, path.string(), options_.cacheRoot, options_.compile));
  std::lock_guard lock(mutex_);
  return bySource_.emplace(key, fablet).first->second;
}

std::unique_ptr<engine::VolumeStage> FabletRuntime::makeStage(const world::FabWorld& world, const world::Object& object,
                                                              const FabletOverrides& overrides) {
  const std::string where = (world.file.empty() ? std::string("fab world") : world.file.string()) + ": object '" +
                            object.name + "'";
  const auto fablet = compiled(object.fablet->path, overrides);
  const nlohmann::json& r = fablet->reflection;
  if (!fablet->volume)
    throw InputError(where + " field 'fablet'", "fablet " + fablet->name +
                                                    " has no @Volume phase, so it cannot give the object's voxels materials");

  nlohmann::json values = object.fablet->uniforms;
  std::vector<std::uint8_t> uniforms;
  BoundTextures textures;
  try {
    textures = bindTextures(r, values, world, where);
    uniforms = openfl::packUniforms(r, values, [&](const std::string& name) -> std::optional<int> {
      for (const auto& m : world.printer.materials)
        if (m.name == name) return world.printer.slotOf(m.id);
      return std::nullopt;
    });
  } catch (const InputError& e) {
    // Name the object too: one fablet may be bound by several objects.
    throw InputError(where, e.what());
  }
  textures.writeDescriptors(uniforms);

  const auto& mesh = *world.shapes[object.shape].mesh;
  const std::vector<glm::dvec3> placedMm = world.placedPositions(object);
  const voxel::VoxelFrame frame = engine::frameOf(world.printer);
  // Buffers hold at most voxelsPerDispatch voxels, and no more than the
  // object's bounding box, so many small objects (instances) stay small.
  geometry::Box3 box;
  for (const auto& p : placedMm) box.extend(p);
  double boxVoxels = 1;
  for (int a = 0; a < 3; ++a) boxVoxels *= std::ceil(box.size()[a] / frame.voxelSizeMm[a]) + 1;
  const std::size_t capacity =
      static_cast<std::size_t>(std::clamp<double>(boxVoxels, 1024, double(options_.voxelsPerDispatch)));

  const auto gpu = device();
  auto frames = std::make_shared<const tessellate::SurfaceFrames>(mesh, placedMm);
  const bool usesDistance = r.at("uses_distance").get<bool>();
  const bool usesNearest = r.at("uses_nearest").get<bool>();
  std::unique_ptr<FabletSurfacePhase> displacement;
  if (fablet->surface) {
    // Interval bounds run once per base triangle; micro vertices run as
    // quads, a fixed number per dispatch.
    std::unique_ptr<Kernel> interval;
    if (fablet->intervalSurface)
      interval = std::make_unique<Kernel>(gpu, *fablet, "interval_surface",
                                          std::clamp<std::size_t>(mesh.triangles.size(), 1, std::size_t(1) << 16),
                                          uniforms, textures.texels);
    // Half the smallest voxel side: the tessellator's stitching strips stay
    // within twice its target, so no micropolygon edge exceeds the voxel.
    const double microEdge = 0.5 * std::min({frame.voxelSizeMm[0], frame.voxelSizeMm[1], frame.voxelSizeMm[2]});
    auto surface = std::make_unique<Kernel>(gpu, *fablet, "surface", std::size_t(1) << 16, uniforms, textures.texels);
    displacement = std::make_unique<FabletSurfacePhase>(frames, *fablet, std::move(surface), std::move(interval),
                                                        microEdge, object.fablet->displacementBoundMm, where);
  }
  const bool queriesNearest = usesDistance || usesNearest;
  std::shared_ptr<const NearestSurface> surface;
  std::shared_ptr<const NearestAttributes> attributes;
  if (usesNearest) attributes = std::make_shared<const NearestAttributes>(*fablet, *frames, where);
  // A displaced surface answers nearest queries from its micro geometry
  // (displaced_nearest.h); the base mesh's BVH is for the others.
  if (queriesNearest && !(displacement && displacement->bound() > 0))
    surface = std::make_shared<const NearestSurface>(std::vector<glm::vec3>(placedMm.begin(), placedMm.end()),
                                                     mesh.triangles);
  auto volume = std::make_unique<Kernel>(gpu, *fablet, "volume", capacity, uniforms, textures.texels);
  NearestUse use{usesDistance, queriesNearest, {}};
  if (std::optional<openfl::DistanceNeeds> needs = openfl::evaluateDistanceBand(r, uniforms)) {
    use.exactness.band = static_cast<float>(needs->band);
    // A margin no float rounding of the fablet's comparisons comes near.
    use.exactness.enough = std::max(0.0f, static_cast<float>(needs->firstStep * (1 - 1e-4) - 1e-4));
  }
  return std::make_unique<FabletVolumeStage>(std::move(volume), r.at("volume").at("mixture_capacity").get<int>(),
                                             compositionSlots(r, uniforms), use, std::move(surface),
                                             std::move(attributes), std::move(displacement), frame);
}

}  // namespace openfab::fablet
