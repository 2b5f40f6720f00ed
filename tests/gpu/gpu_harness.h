#pragma once
// Shared by the Vulkan tests: one device for the whole test binary (opening
// lavapipe costs tens of milliseconds), and a runner that evaluates a GLSL
// expression over an array of vec4 inputs.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/gpu/device.h"

namespace openfab::gpu::test {

// The device named by $OPENFAB_TEST_DEVICE, or the default choice.
Device& testDevice();

// Runs a kernel that, for each input `p` (a vec4), evaluates the GLSL
// statements `body`, which must assign the vec4 `result`; the OpenFL
// standard library is included. With `texels`, they are bound as the
// standard library's texture buffer (OFL_TEXTURE_BINDING 2).
std::vector<glm::vec4> evaluate(const std::string& body, const std::vector<glm::vec4>& inputs,
                                const std::vector<std::uint32_t>& texels = {});

// Deterministic sample points spread over [-range, range]^4, including
// lattice points, negative cells and a few large coordinates.
std::vector<glm::vec4> samplePoints(std::size_t count, float range);

}  // namespace openfab::gpu::test
