// `openfab`: the command line of the OpenFab engine.
// Exit codes: 0 success, 2 bad input (files, fields, sizes, unwritable
// output), 130 cancelled, 1 internal error.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/openfab/commands.h"
#include "app/openfab/compile_command.h"
#include "app/openfab/devices_command.h"
#include "app/openfab/export_command.h"
#include "app/openfab/tiles_command.h"
#include "core/common/error.h"
#include "core/gpu/gpu_error.h"

int main(int argc, char** argv) {
  CLI::App app{"OpenFab: meshes and fablets to printer-ready multi-material voxel slices"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "openfab 0.1.0");
  openfab::cli::addRenderCommand(app);
  openfab::cli::addInfoCommand(app);
  openfab::cli::addCompileCommand(app);
  openfab::cli::addDevicesCommand(app);
  openfab::cli::addExportCommand(app);
  openfab::cli::addTilesCommand(app);
  openfab::cli::addPathsCommand(app);
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const openfab::InputError& e) {
    std::fprintf(stderr, "openfab: error: %s\n", e.what());
    return 2;
  } catch (const openfab::gpu::NoDeviceError& e) {
    // The environment, not OpenFab, is at fault: no Vulkan device for fablets.
    std::fprintf(stderr, "openfab: error: %s\n", e.what());
    return 2;
  } catch (const openfab::CancelledError&) {
    std::fprintf(stderr, "\nopenfab: cancelled; finished slices are kept, rerun with --resume to continue\n");
    return 130;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "openfab: internal error: %s\n", e.what());
    return 1;
  }
}
