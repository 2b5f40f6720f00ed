#include "core/export/mesh_spool.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/error.h"

namespace openfab::exporter {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int err) {
  throw InputError(path.string(), std::string(what) + ": " + std::strerror(err));
}

void writeAll(int fd, const std::filesystem::path& path, const void* data, std::size_t size) {
  auto* bytes = static_cast<const std::uint8_t*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "cannot write mesh spool", errno);
    }
    bytes += n;
    size -= std::size_t(n);
  }
}

// Reads fixed-size records in chunks of about 4 MiB.
template <typename Record>
void readRecords(const std::filesystem::path& path, std::uint64_t count,
                 const std::function<void(std::span<const Record>)>& visit) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot read mesh spool", errno);
  std::vector<Record> chunk((4u << 20) / sizeof(Record));
  std::uint64_t left = count;
  while (left > 0) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(left, chunk.size()));
    std::size_t got = 0;
    auto* dst = reinterpret_cast<std::uint8_t*>(chunk.data());
    while (got < want * sizeof(Record)) {
      ssize_t n = ::read(fd, dst + got, want * sizeof(Record) - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fd);
        throw InputError(path.string(), "mesh spool is shorter than its journal says");
      }
      got += std::size_t(n);
    }
    visit(std::span<const Record>(chunk.data(), want));
    left -= want;
  }
  ::close(fd);
}

}  // namespace

MeshSpool::MeshSpool(std::filesystem::path pointsPath, std::filesystem::path trianglesPath)
    : pointsPath_(std::move(pointsPath)), trianglesPath_(std::move(trianglesPath)) {}

MeshSpool::~MeshSpool() { close(); }

void MeshSpool::open(bool truncate) {
  close();
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : 0);
  pointsFd_ = ::open(pointsPath_.c_str(), flags, 0644);
  if (pointsFd_ < 0) fail(pointsPath_, "cannot create mesh spool", errno);
  trianglesFd_ = ::open(trianglesPath_.c_str(), flags, 0644);
  if (trianglesFd_ < 0) fail(trianglesPath_, "cannot create mesh spool", errno);
}

void MeshSpool::close() {
  if (pointsFd_ >= 0) ::close(pointsFd_);
  if (trianglesFd_ >= 0) ::close(trianglesFd_);
  pointsFd_ = trianglesFd_ = -1;
}

void MeshSpool::start() {
  open(true);
  points_ = triangles_ = 0;
}

void MeshSpool::resume(std::uint64_t points, std::uint64_t triangles) {
  open(false);
  // Records past the journal's counts belong to a slab that never completed.
  const off_t pointBytes = off_t(points * sizeof(LatticePoint));
  const off_t triangleBytes = off_t(triangles * sizeof(std::array<std::uint32_t, 3>));
  if (::lseek(pointsFd_, 0, SEEK_END) < pointBytes || ::lseek(trianglesFd_, 0, SEEK_END) < triangleBytes)
    throw InputError(pointsPath_.parent_path().string(), "mesh spool is shorter than its journal says; "
                                                         "run again without --resume");
  if (::ftruncate(pointsFd_, pointBytes) != 0) fail(pointsPath_, "cannot truncate mesh spool", errno);
  if (::ftruncate(trianglesFd_, triangleBytes) != 0) fail(trianglesPath_, "cannot truncate mesh spool", errno);
  ::lseek(pointsFd_, 0, SEEK_END);
  ::lseek(trianglesFd_, 0, SEEK_END);
  points_ = points;
  triangles_ = triangles;
}

void MeshSpool::append(std::span<const LatticePoint> points,
                       std::span<const std::array<std::uint32_t, 3>> triangles) {
  writeAll(pointsFd_, pointsPath_, points.data(), points.size_bytes());
  writeAll(trianglesFd_, trianglesPath_, triangles.data(), triangles.size_bytes());
  points_ += points.size();
  triangles_ += triangles.size();
}

void MeshSpool::sync() {
  if (::fdatasync(pointsFd_) != 0) fail(pointsPath_, "cannot write mesh spool", errno);
  if (::fdatasync(trianglesFd_) != 0) fail(trianglesPath_, "cannot write mesh spool", errno);
}

void MeshSpool::forEachPoint(const std::function<void(std::span<const LatticePoint>)>& visit) const {
  readRecords<LatticePoint>(pointsPath_, points_, visit);
}

void MeshSpool::forEachTriangle(
    const std::function<void(std::span<const std::array<std::uint32_t, 3>>)>& visit) const {
  readRecords<std::array<std::uint32_t, 3>>(trianglesPath_, triangles_, visit);
}

void MeshSpool::removeFiles() {
  close();
  std::error_code ec;
  std::filesystem::remove(pointsPath_, ec);
  std::filesystem::remove(trianglesPath_, ec);
}

}  // namespace openfab::exporter
