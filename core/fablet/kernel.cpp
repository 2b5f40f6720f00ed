#include "core/fablet/kernel.h"

#include <cstring>
#include <stdexcept>

#include "core/openfl/kernel_status.h"

namespace openfab::fablet {

Kernel::Kernel(std::shared_ptr<gpu::Device> device, const openfl::CompiledFablet& fablet, const std::string& phase,
               std::size_t elementCapacity, std::span<const std::uint8_t> uniforms, std::span<const std::uint32_t> texels)
    : device_(std::move(device)), fablet_(fablet.name),
      phase_(phase == "volume" ? "@Volume" : phase == "surface" ? "@Surface" : "@Surface (interval variant)"),
      loopLimit_(fablet.reflection.at("loop_limit").at("default").get<std::uint32_t>()), capacity_(elementCapacity) {
  const auto& module = phase == "volume" ? fablet.volume : phase == "surface" ? fablet.surface : fablet.intervalSurface;
  if (!module) throw std::logic_error("fablet " + fablet.name + " has no " + phase_ + " kernel");
  const nlohmann::json& stage = fablet.reflection.at(phase);
  gpu::PipelineDescription description;
  description.spirv = module->spirv;
  for (const auto& b : stage.at("bindings")) {
    const std::string role = b.at("role");
    const std::uint32_t words = b.value("element_words", 0u);
    description.bindings.push_back(gpu::bindingKindNamed(b.at("kind").get<std::string>()));
    roles_.push_back(role);
    elementWords_.push_back(words);
    // Whole-buffer roles: the status words, the uniforms, the texels. A
    // buffer is never empty (Vulkan forbids it), hence the 16-byte floor.
    std::size_t bytes = words ? std::size_t(words) * 4 * capacity_
                        : role == "uniforms" ? uniforms.size()
                        : role == "texels"   ? texels.size() * 4
                                             : 8;
    buffers_.push_back(device_->createBuffer(std::max<std::size_t>(bytes, 16)));
  }
  description.pushConstantBytes = stage.at("push_constant_bytes").get<std::uint32_t>();
  pipeline_ = device_->pipeline(description);
  for (std::size_t i = 0; i < buffers_.size(); ++i) {
    bindings_.push_back({static_cast<std::uint32_t>(i), &buffers_[i], elementWords_[i] * 4});
    if (roles_[i] == "uniforms") std::memcpy(buffers_[i].bytes().data(), uniforms.data(), uniforms.size());
    if (roles_[i] == "texels") std::memcpy(buffers_[i].bytes().data(), texels.data(), texels.size() * 4);
  }
}

Kernel::~Kernel() {
  if (compiled_.valid()) compiled_.wait();
}

void Kernel::compileAhead() {
  if (!compiled_.valid()) compiled_ = std::async(std::launch::async, [this] { compile(); });
}

void Kernel::compile() { device_->compile(*pipeline_, bindings_); }

int Kernel::index(const std::string& role) const {
  for (std::size_t i = 0; i < roles_.size(); ++i)
    if (roles_[i] == role) return static_cast<int>(i);
  return -1;
}


std::uint32_t Kernel::elementWords(const std::string& role) const {
  const int i = index(role);
  if (i < 0) throw std::logic_error("kernel has no binding '" + role + "'");
  return elementWords_[i];
}

std::span<std::uint32_t> Kernel::words(const std::string& role) {
  const int i = index(role);
  if (i < 0) throw std::logic_error("kernel has no binding '" + role + "'");
  return buffers_[i].as<std::uint32_t>();
}

void Kernel::run(std::uint32_t count, std::span<const std::byte> push) {
  if (count > capacity_) throw std::logic_error("kernel dispatch larger than its buffers");
  if (count == 0) return;
  if (compiled_.valid()) compiled_.get();  // its failure (a lost device) is this run's
  auto status = words("status");
  status[0] = 0;
  status[1] = ~0u;
  device_->dispatch(*pipeline_, bindings_, count, push);
  openfl::checkKernelStatus(fablet_, phase_, std::span<const std::uint32_t, 2>(status.data(), 2), loopLimit_);
}

void Kernel::failTooManyMaterials(std::uint32_t element) const {
  openfl::throwTooManyMaterials(fablet_, phase_, element);
}

std::size_t Kernel::bytes() const {
  std::size_t total = 0;
  for (const auto& b : buffers_) total += b.memoryBytes();
  return total;
}

void compileKernels(const std::shared_ptr<gpu::Device>& device, const openfl::CompiledFablet& fablet) {
  // In the order a render runs them. One element and empty uniforms and
  // texels: the driver's code depends on the kinds of the bindings, not on
  // their contents, and every texel view spans whole granules
  // (gpu::texelViewBytes), as a real stage's do.
  const std::pair<const std::optional<openfl::CompiledModule>*, const char*> phases[] = {
      {&fablet.intervalSurface, "interval_surface"}, {&fablet.surface, "surface"}, {&fablet.volume, "volume"}};
  for (const auto& [module, phase] : phases)
    if (*module) Kernel(device, fablet, phase, 1, {}, {}).compile();
}

}  // namespace openfab::fablet
