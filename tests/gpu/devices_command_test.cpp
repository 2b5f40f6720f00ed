// `openfab devices` through CLI11, as main.cpp will register it.
#include "app/openfab/devices_command.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/gpu/gpu_harness.h"

namespace openfab::cli {
namespace {

std::string runCli(std::vector<std::string> args) {
  CLI::App app("openfab");
  addDevicesCommand(app);
  args.insert(args.begin(), "openfab");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  try {
    app.parse(int(argv.size()), argv.data());
  } catch (...) {
    testing::internal::GetCapturedStdout();
    throw;
  }
  std::fflush(stdout);
  return testing::internal::GetCapturedStdout();
}

TEST(DevicesCommand, ListsDevicesAndMarksTheChosenOne) {
  const auto& device = gpu::test::testDevice().info();
  const std::string out = runCli({"devices", "--device", std::to_string(device.index)});
  EXPECT_NE(out.find("* " + std::to_string(device.index) + ": " + device.name), std::string::npos) << out;
  EXPECT_NE(out.find("storage buffer range"), std::string::npos) << out;
  EXPECT_NE(out.find("workgroups up to " + std::to_string(device.maxComputeWorkGroupCount[0])), std::string::npos);
  EXPECT_EQ(std::count(out.begin(), out.end(), '*'), 2) << out;  // one device line, one legend line
}

TEST(DevicesCommand, UnknownDeviceIsAnInputError) {
  EXPECT_THROW(runCli({"devices", "--device", "no-such-gpu"}), InputError);
}

}  // namespace
}  // namespace openfab::cli
