#include "export_test_support.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>

#include <unistd.h>

namespace openfab::exporter::testing {

std::filesystem::path scratchFolder(const std::string& name) {
  // The process id keeps concurrent test runs (other build folders) apart.
  auto dir = std::filesystem::temp_directory_path() /
             ("openfab-export-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> listFiles(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(std::filesystem::relative(e.path(), dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
long statistic(const std::string& text, const std::string& label) {
  std::smatch m;
  if (std::regex_search(text, m, std::regex(label + R"([^:]*:\s*(-?\d+))"))) return std::stol(m[1]);
  return -1;
}
}  // namespace

AdmeshVerdict runAdmesh(const std::filesystem::path& stl) {
  AdmeshVerdict v;
  // -e: edges must match exactly (no tolerance welding hides gaps);
  // -d: check normal directions. Nothing is written back.
  const std::string command = std::string(ADMESH_EXECUTABLE) + " -e -d '" + stl.string() + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return v;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), int(buf.size()), pipe)) v.output += buf.data();
  v.ran = ::pclose(pipe) == 0;
  v.facets = statistic(v.output, "Number of facets");
  v.parts = statistic(v.output, "Number of parts");
  v.disconnected = statistic(v.output, "Total disconnected facets");
  v.normalsFixed = statistic(v.output, "Normals fixed");
  std::smatch m;
  if (std::regex_search(v.output, m, std::regex(R"(Volume\s*:\s*(-?[0-9.eE+-]+))"))) v.volume = std::stod(m[1]);
  v.degenerate = statistic(v.output, "Degenerate facets");
  v.edgesFixed = statistic(v.output, "Edges fixed");
  v.facetsAdded = statistic(v.output, "Facets added");
  v.backwardsEdges = statistic(v.output, "Backwards edges");
  return v;
}

FileSizeLimit::FileSizeLimit(rlim_t bytes) {
  ::getrlimit(RLIMIT_FSIZE, &saved_);
  savedHandler_ = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limit = saved_;
  limit.rlim_cur = bytes;
  ::setrlimit(RLIMIT_FSIZE, &limit);
}

FileSizeLimit::~FileSizeLimit() {
  ::setrlimit(RLIMIT_FSIZE, &saved_);
  std::signal(SIGXFSZ, savedHandler_);
}

}  // namespace openfab::exporter::testing
