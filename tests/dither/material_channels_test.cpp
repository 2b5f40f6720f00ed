// Channels are numbered in order of first appearance in the grid (voxel,
// then place in its mixture), however the scan is split.
#include <gtest/gtest.h>

#include "core/dither/material_channels.h"

namespace openfab {
namespace {

TEST(MaterialChannels, NumbersSlotsInOrderOfFirstAppearanceAcrossChunks) {
  // Three million voxels, many scan chunks: slot 7 first appears late, 5
  // and 9 together in one voxel (5 listed first), 3 at the very start and
  // again everywhere.
  engine::MixtureGrid grid(3'000'000, 2);
  const float half[] = {0.5f, 0.5f}, one[] = {1.0f};
  for (std::size_t v = 0; v < grid.voxelCount(); v += 1000) grid.setSingle(v, 3);
  const engine::MaterialSlot fiveNine[] = {5, 9};
  grid.set(1'700'001, fiveNine, half);
  const engine::MaterialSlot seven[] = {7};
  grid.set(2'900'003, seven, one);
  const engine::MaterialSlot nineSeven[] = {9, 7};
  grid.set(2'999'999, nineSeven, half);

  dither::MaterialChannels channels;
  EXPECT_TRUE(channels.addFrom(grid));
  ASSERT_EQ(channels.count(), 4);
  EXPECT_EQ(channels.slotOf(0), 3);
  EXPECT_EQ(channels.slotOf(1), 5);
  EXPECT_EQ(channels.slotOf(2), 9);
  EXPECT_EQ(channels.slotOf(3), 7);
  EXPECT_EQ(channels.channelOf(7), 3);
  EXPECT_EQ(channels.channelOf(1), -1);
  // Nothing new the second time; a new slot is numbered after the rest.
  EXPECT_FALSE(channels.addFrom(grid));
  grid.setSingle(0, 1);
  EXPECT_TRUE(channels.addFrom(grid));
  EXPECT_EQ(channels.channelOf(1), 4);
}

TEST(MaterialChannels, ScansOnlyWhileAPossibleSlotIsUnseen) {
  // The grid's writer promises slots 2 and 4. Once both are numbered the
  // grid is not scanned: a slot that breaks the promise (6, written here
  // only to see whether the grid was read) is not found.
  engine::MixtureGrid grid(1000, 2);
  grid.setPossibleSlots(engine::slotBit(2) | engine::slotBit(4));
  const engine::MaterialSlot fourTwo[] = {4, 2};
  const float half[] = {0.5f, 0.5f};
  grid.set(10, fourTwo, half);
  dither::MaterialChannels channels;
  EXPECT_TRUE(channels.addFrom(grid));
  ASSERT_EQ(channels.count(), 2);
  EXPECT_EQ(channels.slotOf(0), 4);
  grid.setSingle(20, 6);
  EXPECT_FALSE(channels.addFrom(grid));
  EXPECT_EQ(channels.channelOf(6), -1);
  // A promise that includes it, and the scan finds it.
  grid.setPossibleSlots(grid.possibleSlots() | engine::slotBit(6));
  EXPECT_TRUE(channels.addFrom(grid));
  EXPECT_EQ(channels.channelOf(6), 2);
}

}  // namespace
}  // namespace openfab
