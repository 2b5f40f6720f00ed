#include "core/export/staged_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/common/error.h"

namespace openfab::exporter {

StagedFile::StagedFile(std::filesystem::path target)
    : target_(std::move(target)),
      temp_(target_.parent_path() /
            ("." + target_.filename().string() + ".tmp-" + std::to_string(::getpid()))) {}

StagedFile::~StagedFile() {
  if (!committed_) ::unlink(temp_.c_str());
}

void StagedFile::commit() {
  int err = 0;
  int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    err = errno;
  } else {
    if (::fdatasync(fd) != 0) err = errno;
    ::close(fd);
  }
  if (err == 0 && std::rename(temp_.c_str(), target_.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp_.c_str());
    throw InputError(target_.string(), std::string("cannot write file: ") + std::strerror(err));
  }
  committed_ = true;
}

}  // namespace openfab::exporter
