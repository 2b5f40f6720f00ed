#pragma once
// One compiled OpenFL module made ready to run on a device: its pipeline,
// built from the module's reflection (bindings, push constants), and one
// buffer per binding role. Per-element buffers hold a fixed number of
// elements, so a kernel's memory is known when it is made and does not grow
// with the print; callers run larger batches chunk by chunk.
#include <cstdint>
#include <future>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gpu/device.h"
#include "core/openfl/compiler.h"

namespace openfab::fablet {

class Kernel {
 public:
  // `phase` is the module's name in reflection ("surface", "volume" or
  // "interval_surface"); `uniforms` the packed uniform buffer, `texels` the texture
  // buffer.
  Kernel(std::shared_ptr<gpu::Device> device, const openfl::CompiledFablet& fablet, const std::string& phase,
         std::size_t elementCapacity, std::span<const std::uint8_t> uniforms, std::span<const std::uint32_t> texels);
  // A compile in flight reads the buffers and bindings in place; it ends
  // before they go.
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;
  ~Kernel();

  std::size_t capacity() const { return capacity_; }
  // Words per element of a per-element role.
  std::uint32_t elementWords(const std::string& role) const;
  // The mapped buffer of a role; per-element ones hold capacity() elements.
  std::span<std::uint32_t> words(const std::string& role);

  // Runs `count` <= capacity() elements; `push` follows the dispatch header.
  // Throws the InputError of a runaway loop, naming the fablet, the phase
  // and the element.
  void run(std::uint32_t count, std::span<const std::byte> push = {});
  // The InputError of element `element` of the last run given more than
  // openfl::abi::kMaxMixtureEntries materials, which its reader finds.
  [[noreturn]] void failTooManyMaterials(std::uint32_t element) const;

  // Starts the driver's compile of the pipeline on another thread
  // (gpu::Device::compile); run() waits for it.
  void compileAhead();
  // The same, on this thread.
  void compile();

  // The device memory its buffers hold.
  std::size_t bytes() const;

 private:
  int index(const std::string& role) const;

  std::shared_ptr<gpu::Device> device_;
  std::shared_ptr<const gpu::ComputePipeline> pipeline_;
  std::string fablet_, phase_;
  std::uint32_t loopLimit_;
  std::size_t capacity_;
  std::vector<std::string> roles_;
  std::vector<std::uint32_t> elementWords_;
  std::vector<gpu::Buffer> buffers_;
  std::vector<gpu::BufferBinding> bindings_;
  std::future<void> compiled_;
};

// Has the driver compile every kernel of `fablet` now, on this thread,
// for bindings like those of any stage made from it later. The device
// keeps pipelines by content, so such a stage's kernels find the compiled
// code: the Studio starts this as soon as an edit compiles, and the driver's
// compile (about 100 ms a kernel on lavapipe) runs while the print is placed.
void compileKernels(const std::shared_ptr<gpu::Device>& device, const openfl::CompiledFablet& fablet);

}  // namespace openfab::fablet
