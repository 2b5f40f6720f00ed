#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/error.h"
#include "core/dither/ditherer.h"
#include "mixture_fixtures.h"

namespace openfab::dither {
namespace {

using testing::Mixture;

TEST(ThresholdDitherer, TakesTheLargestQuantityAndKeepsVoid) {
  engine::MixtureGrid grid(4, 3);
  const engine::MaterialSlot m[] = {5, 2, 9};
  const float q1[] = {0.2f, 0.5f, 0.3f}, q2[] = {0.4f, 0.4f, 0.2f};
  grid.set(0, m, q1);
  grid.set(1, m, q2);  // tie between slots 5 and 2: the lower slot wins
  grid.setSingle(3, 7);
  std::vector<std::uint8_t> slots(4, 99);
  ThresholdDitherer().ditherSlab(grid, {4, 1, 1, 0}, slots);
  EXPECT_EQ(slots, (std::vector<std::uint8_t>{2, 2, 0, 7}));
}

TEST(MakeDitherer, KnowsEveryMethodByName) {
  ASSERT_EQ(ditherMethods().size(), 5u);
  for (const std::string& name : ditherMethods()) {
    if (name == "tiles") {
      // Only with the world's tile library.
      EXPECT_THROW(makeDitherer(name, world::FabWorld{}), InputError);
      continue;
    }
    EXPECT_EQ(makeDitherer(name, world::FabWorld{})->name(), name);
  }
  try {
    makeDitherer("jarvis", world::FabWorld{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: threshold, floyd-steinberg"), std::string::npos);
  }
}

// Every ditherer: void stays void, and a voxel only gets a material of its
// own mixture, whatever its neighbours hold.
TEST(Ditherers, NeverInventMaterialsOrFillVoid) {
  testing::TestPrint print = testing::gradedBall(20);
  for (const char* name : {"threshold", "floyd-steinberg", "error-diffusion-3d", "blue-noise"}) {
    auto d = makeDitherer(name, world::FabWorld{});
    const auto slots = testing::ditherPrint(*d, print, 3);
    for (int z = 0; z < print.nz; ++z)
      for (int y = 0; y < print.ny; ++y)
        for (int x = 0; x < print.nx; ++x) {
          const Mixture m = print.mixture(x, y, z);
          const auto s = slots[(std::size_t(z) * print.ny + y) * print.nx + x];
          if (m.slots.empty())
            ASSERT_EQ(s, 0) << name;
          else
            ASSERT_NE(std::find(m.slots.begin(), m.slots.end(), s), m.slots.end()) << name;
        }
  }
}

}  // namespace
}  // namespace openfab::dither
