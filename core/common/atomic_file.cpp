#include "core/common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/common/error.h"

namespace openfab {
namespace {

std::string systemError(int err) { return std::strerror(err); }

// Writes all of `data` to `fd`, retrying short writes; returns errno or 0.
int writeAll(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes, Durable durable) {
  const std::filesystem::path tmp =
      path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path.string(), "cannot create file: " + systemError(errno));
  int err = writeAll(fd, bytes.data(), bytes.size());
  // fdatasync is what makes a disk-full error visible before the rename.
  if (err == 0 && durable == Durable::yes && ::fdatasync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw InputError(path.string(), "cannot write file: " + systemError(err));
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view text, Durable durable) {
  writeFileAtomically(
      path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), durable);
}

void appendLine(const std::filesystem::path& path, std::string_view line, Durable durable) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path.string(), "cannot open journal: " + systemError(errno));
  std::string text(line);
  text += '\n';
  int err = writeAll(fd, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  if (err == 0 && durable == Durable::yes && ::fdatasync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) throw InputError(path.string(), "cannot write journal: " + systemError(err));
}

}  // namespace openfab
