#include "core/common/install_layout.h"

#include <system_error>

namespace openfab::install {
namespace {

std::optional<std::filesystem::path> findPrefix() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const std::filesystem::path bin = exe.parent_path();
  if (bin.filename() != OPENFAB_INSTALL_BINDIR) return std::nullopt;
  std::filesystem::path prefix = bin.parent_path();
  if (!std::filesystem::is_directory(prefix / OPENFAB_INSTALL_DATADIR / "shaders", ec)) return std::nullopt;
  return prefix;
}

}  // namespace

const std::optional<std::filesystem::path>& installedPrefix() {
  static const std::optional<std::filesystem::path> prefix = findPrefix();
  return prefix;
}

std::filesystem::path dataDir() {
  if (const auto& prefix = installedPrefix()) return *prefix / OPENFAB_INSTALL_DATADIR;
  return OPENFAB_SOURCE_DIR;
}

}  // namespace openfab::install
