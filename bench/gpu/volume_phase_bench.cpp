// Volume-phase benchmark (issue 3): a 3-octave Perlin "marble" kernel, the
// shape of a fablet's volume phase, evaluated for every voxel of a slab.
// Reports glslang compile time, the time from start to the first slab's
// result on the host, and throughput in voxels/s per workgroup size, as
// JSON (stdout, or the file given with --out). --device picks the device.
// Besides wall time it reports the process CPU time of the dispatches, so
// a run on a shared, loaded machine still tells what two free cores give.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <future>
#include <iostream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "core/gpu/device.h"
#include "core/gpu/glsl_compiler.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace openfab::gpu;

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Voxel centres from the slab grid, marble veins from turbulence; one float
// (the fraction of the first material) per voxel, as a two-material
// MaterialComposition would need.
const char* kMarbleKernel = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "openfl/stdlib.glsl"
#include "openfl/dispatch.glsl"
layout(std140, binding = 0) uniform Slab {
  uvec4 size;        // nx, ny, nz
  vec4 origin;       // centre of voxel (0, 0, 0), mm
  vec4 voxelSize;    // mm
} slab;
layout(std430, binding = 1) writeonly buffer Fraction { float fraction[]; };
void main() {
  if (!ofl_dispatch_active()) return;
  uvec3 voxel = ofl_voxel_coordinate(ofl_dispatch_element(), slab.size.xyz);
  vec3 p = slab.origin.xyz + vec3(voxel) * slab.voxelSize.xyz;
  float veins = sin(p.x * 0.8 + 6.0 * ofl_turbulence(p * 0.15, 3, 2.0, 0.5));
  fraction[ofl_dispatch_local()] = 0.5 + 0.5 * veins;
}
)";

struct SlabParams {
  std::uint32_t size[4];
  float origin[4];
  float voxelSize[4];
};

PipelineDescription marblePipeline(std::vector<std::uint32_t> spirv, std::uint32_t localSize) {
  PipelineDescription d;
  d.spirv = std::move(spirv);
  d.bindings = {BindingKind::Uniform, BindingKind::Storage};
  d.localSize = localSize;
  return d;
}

// User + system CPU seconds of this process, lavapipe's worker threads included.
double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](timeval t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The machine's load while measuring: wall-clock rates are only meaningful
// next to it.
double loadAverage() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const Clock::time_point start = Clock::now();
  std::string out, selector;
  std::uint32_t nx = 1024, ny = 1024, nz = 8;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--out") out = argv[i + 1];
    else if (flag == "--device") selector = argv[i + 1];
    else if (flag == "--slab-z") nz = std::uint32_t(std::stoul(argv[i + 1]));
    else {
      std::cerr << "usage: " << argv[0] << " [--out FILE.json] [--device INDEX|NAME] [--slab-z N]\n";
      return 2;
    }
  }
  const std::uint64_t voxels = std::uint64_t(nx) * ny * nz;

  // First slab: everything a cold run pays before the engine sees results.
  // The fablet compiles while the Vulkan device opens, as the engine can
  // do: the two are independent and each takes tens of milliseconds.
  double coldCompileMs = 0;
  auto compiled = std::async(std::launch::async, [&] {
    const Clock::time_point begin = Clock::now();
    auto words = compileGlslCompute(kMarbleKernel, standardShaderDir(), "marble.comp");
    coldCompileMs = msSince(begin);
    return words;
  });
  Device device(selector);
  const double deviceMs = msSince(start);
  std::vector<std::uint32_t> spirv = compiled.get();
  const double compiledAtMs = msSince(start);
  const std::uint32_t defaultLocalSize = 256;
  Clock::time_point t = Clock::now();
  auto pipeline = device.pipeline(marblePipeline(spirv, defaultLocalSize));
  const double pipelineMs = msSince(t);
  Buffer params = device.createBuffer(sizeof(SlabParams));
  const SlabParams slab{{nx, ny, nz, 0}, {0.05f, 0.05f, 0.05f, 0}, {0.1f, 0.1f, 0.1f, 0}};
  std::memcpy(params.bytes().data(), &slab, sizeof slab);
  Buffer fraction = device.createBuffer(voxels * sizeof(float));
  const BufferBinding bindings[] = {{0, &params, 0}, {1, &fraction, sizeof(float)}};
  t = Clock::now();
  device.dispatch(*pipeline, bindings, voxels);
  const double firstDispatchMs = msSince(t);
  const double firstResultMs = msSince(start);
  const float probe = fraction.as<const float>()[voxels / 2];

  std::vector<double> compiles;
  for (int i = 0; i < 5; ++i) {
    t = Clock::now();
    compileGlslCompute(kMarbleKernel, standardShaderDir(), "marble.comp");
    compiles.push_back(msSince(t));
  }

  constexpr int kRuns = 5;
  nlohmann::json throughput = nlohmann::json::array();
  double best = 0;
  std::uint32_t bestLocal = 0;
  for (std::uint32_t local : {64u, 128u, 256u, 512u, 1024u}) {
    if (local > device.info().maxComputeWorkGroupSize[0] || local > device.info().maxComputeWorkGroupInvocations)
      continue;
    auto p = device.pipeline(marblePipeline(spirv, local));
    device.dispatch(*p, bindings, voxels);  // warm-up: the driver compiles lazily
    std::vector<double> runs;
    const double cpuStart = cpuSeconds();
    for (int i = 0; i < kRuns; ++i) {
      t = Clock::now();
      device.dispatch(*p, bindings, voxels);
      runs.push_back(msSince(t));
    }
    const double cpuPerRun = (cpuSeconds() - cpuStart) / kRuns;
    const double rate = double(voxels) / (median(runs) / 1000.0);
    throughput.push_back({{"local_size", local},
                          {"median_ms", median(runs)},
                          {"voxels_per_s", rate},
                          {"cpu_s_per_slab", cpuPerRun},
                          {"voxels_per_cpu_s", double(voxels) / cpuPerRun}});
    if (rate > best) {
      best = rate;
      bestLocal = local;
    }
  }

  const double compileMs = median(compiles);
  nlohmann::json report = {
      {"benchmark", "volume_phase_marble"},
      {"device", device.info().name},
      {"device_type", std::string(deviceTypeName(device.info().type))},
      {"slab", {nx, ny, nz}},
      {"voxels", voxels},
      {"kernel", "0.5 + 0.5 * sin(0.8 x + 6 * turbulence(0.15 p, 3 octaves))"},
      {"probe_value", probe},
      {"device_open_ms", deviceMs},
      {"compiled_at_ms", compiledAtMs},
      {"compile_ms", {{"cold", coldCompileMs}, {"median_warm", compileMs}}},
      {"pipeline_ms", pipelineMs},
      {"first_dispatch_ms", firstDispatchMs},
      {"first_dispatch_local_size", defaultLocalSize},
      {"first_result_ms", firstResultMs},
      {"throughput", throughput},
      {"best", {{"local_size", bestLocal}, {"voxels_per_s", best}}},
      {"load_average_1min", loadAverage()},
      {"targets", {{"voxels_per_s", 60e6}, {"compile_ms", 150}, {"first_result_ms", 300}}},
      {"meets", {{"voxels_per_s", best >= 60e6}, {"compile_ms", compileMs <= 150}, {"first_result_ms", firstResultMs <= 300}}},
  };
  if (out.empty()) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::ofstream file(out);
    file << report.dump(2) << "\n";
    if (!file) {
      std::cerr << "cannot write " << out << "\n";
      return 2;
    }
  }
  return 0;
}
