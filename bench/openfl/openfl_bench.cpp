// OpenFL benchmark: compile time of the Marble fablet (samples/fablets,
// three octaves of Perlin turbulence), its volume-phase throughput on the
// Vulkan device, and the time from start (source text in hand) to the
// first slab's mixtures read back. Writes one JSON object (stdout or --json).
// Targets on 2 cores with lavapipe: >= 60 M voxels/s, compile <= 150 ms,
// first slab <= 300 ms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/gpu/device.h"
#include "core/openfl/compiler.h"
#include "core/openfl/uniform_binder.h"

using namespace openfab;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct VolumeRun {
  std::vector<gpu::Buffer> buffers;
  std::vector<gpu::BufferBinding> bindings;
  std::shared_ptr<const gpu::ComputePipeline> pipeline;
  std::vector<std::byte> push;
};

// Buffers for `voxels` voxels of an nx x ny slab, uniforms bound.
VolumeRun prepare(gpu::Device& device, const openfl::CompiledFablet& fablet, int nx, int ny, int nz) {
  const nlohmann::json& stage = fablet.reflection["volume"];
  const std::size_t voxels = std::size_t(nx) * ny * nz;
  std::vector<std::uint8_t> uniforms = openfl::packUniforms(
      fablet.reflection, {{"light", "white"}, {"dark", "black"}, {"scale", 1.7}, {"distortion", 4.0}},
      [](const std::string& name) { return std::optional<int>(name == "white" ? 1 : 2); });
  VolumeRun run;
  gpu::PipelineDescription description;
  description.spirv = fablet.volume->spirv;
  description.pushConstantBytes = stage["push_constant_bytes"];
  for (const auto& b : stage["bindings"]) {
    description.bindings.push_back(gpu::bindingKindNamed(b["kind"].get<std::string>()));
    std::uint32_t words = b.value("element_words", 0u);
    run.buffers.push_back(device.createBuffer(words ? words * 4 * voxels : b["role"] == "uniforms" ? uniforms.size() : 64));
  }
  for (std::size_t i = 0; i < run.buffers.size(); ++i) {
    const auto& b = stage["bindings"][i];
    run.bindings.push_back({static_cast<std::uint32_t>(i), &run.buffers[i], b.value("element_words", 0u) * 4});
    if (b["role"] == "uniforms") std::memcpy(run.buffers[i].bytes().data(), uniforms.data(), uniforms.size());
    if (b["role"] == "items") {
      auto index = run.buffers[i].as<std::int32_t>();
      for (std::size_t v = 0; v < voxels; ++v) {
        index[4 * v] = static_cast<std::int32_t>(v % nx);
        index[4 * v + 1] = static_cast<std::int32_t>((v / nx) % ny);
        index[4 * v + 2] = static_cast<std::int32_t>(v / (std::size_t(nx) * ny));
      }
    }
  }
  run.pipeline = device.pipeline(description);
  run.push.resize(openfl::abi::kVolumePushBytes - gpu::kDispatchHeaderBytes);
  const float geometry[8] = {0, 0, 0, 0, 0.085f, 0.085f, 0.03f, 0};  // 300 DPI x 30 um layers
  std::memcpy(run.push.data() + openfl::abi::kVolumeOriginOffset - gpu::kDispatchHeaderBytes, geometry, sizeof geometry);
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"OpenFL compile time and Marble volume-phase throughput"};
  std::string jsonPath, deviceName;
  int slab = 1024, layers = 8, repeats = 5;
  app.add_option("--json", jsonPath, "Write the JSON report here instead of stdout");
  app.add_option("--device", deviceName, "Vulkan device (see `openfab devices`)");
  app.add_option("--slab", slab, "Slab width and depth in voxels")->check(CLI::Range(16, 8192));
  app.add_option("--layers", layers, "Layers per slab")->check(CLI::Range(1, 256));
  app.add_option("--repeats", repeats, "Timed repetitions")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);

  std::ifstream in(std::string(OPENFAB_SAMPLES) + "/fablets/Marble.ofl", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string source = text.str();

  gpu::Device device(deviceName);
  // Time to first slab: compile, pipeline, one slab, from the source text.
  const auto start = std::chrono::steady_clock::now();
  openfl::CompiledFablet marble = openfl::compileFablet(source, "Marble.ofl");
  VolumeRun first = prepare(device, marble, slab, slab, 1);
  device.dispatch(*first.pipeline, first.bindings, std::uint64_t(slab) * slab, first.push);
  const double firstSlab = seconds(start);

  std::vector<double> compile, frontEnd;
  openfl::CompileOptions glslOnly;
  glslOnly.generateSpirv = false;
  for (int i = 0; i < repeats; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    openfl::compileFablet(source, "Marble.ofl");
    compile.push_back(seconds(t0));
    t0 = std::chrono::steady_clock::now();
    openfl::compileFablet(source, "Marble.ofl", glslOnly);
    frontEnd.push_back(seconds(t0));
  }

  const std::uint64_t voxels = std::uint64_t(slab) * slab * layers;
  VolumeRun run = prepare(device, marble, slab, slab, layers);
  device.dispatch(*run.pipeline, run.bindings, voxels, run.push);  // warm-up
  std::vector<double> dispatch;
  for (int i = 0; i < repeats; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    device.dispatch(*run.pipeline, run.bindings, voxels, run.push);
    dispatch.push_back(seconds(t0));
  }
  const double perDispatch = median(dispatch);
  nlohmann::json report = {
      {"benchmark", "openfl"},
      {"device", device.info().name},
      {"fablet", "samples/fablets/Marble.ofl (3-octave Perlin turbulence)"},
      {"compile_ms", {{"median", 1e3 * median(compile)}, {"target", 150}}},
      {"front_end_and_glsl_ms", 1e3 * median(frontEnd)},
      {"first_slab_ms", {{"value", 1e3 * firstSlab}, {"slab_voxels", std::uint64_t(slab) * slab}, {"target", 300}}},
      {"volume_phase",
       {{"voxels", voxels}, {"seconds", perDispatch}, {"mvoxels_per_s", voxels / perDispatch / 1e6}, {"target_mvoxels_per_s", 60},
        {"bytes_per_voxel", 16 + 4 * marble.reflection["volume"]["mixture_record_words"].get<int>()}}},
  };
  std::string out = report.dump(2) + "\n";
  if (jsonPath.empty()) std::fputs(out.c_str(), stdout);
  else writeFileAtomically(jsonPath, out);
  return 0;
}
