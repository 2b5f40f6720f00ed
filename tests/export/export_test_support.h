#pragma once
// Helpers shared by the exporter tests: scratch folders, file reading and
// the independent admesh check.
#include <sys/resource.h>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace openfab::exporter::testing {

// A fresh, empty folder under the system temp dir, named after the test.
std::filesystem::path scratchFolder(const std::string& name);
std::vector<std::uint8_t> readBytes(const std::filesystem::path& path);
// Every regular file under `dir`, relative, sorted.
std::vector<std::string> listFiles(const std::filesystem::path& dir);

// admesh's verdict on an STL: its statistics before any repair.
struct AdmeshVerdict {
  bool ran = false;
  std::string output;
  long facets = -1, parts = -1, disconnected = -1, degenerate = -1, edgesFixed = -1, facetsAdded = -1,
       backwardsEdges = -1, normalsFixed = -1;
  double volume = 0;  // signed: positive when the normals point outward
  // Every facet has three matched edges (exactly, no tolerance), nothing
  // needed fixing, and the surface is oriented outward.
  bool closedManifold() const {
    return ran && facets > 0 && disconnected == 0 && degenerate == 0 && edgesFixed == 0 && facetsAdded == 0 &&
           backwardsEdges == 0 && normalsFixed == 0 && volume > 0;
  }
};
AdmeshVerdict runAdmesh(const std::filesystem::path& stl);

// While alive, files this process writes are limited to `bytes` (EFBIG, like
// a full disk, with SIGXFSZ ignored).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes);
  ~FileSizeLimit();

 private:
  rlimit saved_{};
  void (*savedHandler_)(int) = nullptr;
};

}  // namespace openfab::exporter::testing
