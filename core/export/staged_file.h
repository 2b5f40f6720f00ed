#pragma once
// A file written by a library that wants a path of its own (OpenMesh,
// lib3mf, libzip): the library writes a hidden temporary next to the
// target, and commit() flushes it to disk and renames it over the target.
// Until commit() succeeds the target name never holds a partial file; a
// destroyed, uncommitted StagedFile removes its temporary.
#include <filesystem>

namespace openfab::exporter {

class StagedFile {
 public:
  explicit StagedFile(std::filesystem::path target);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // fdatasync (where a full disk shows up) then rename. Throws InputError
  // naming the target on failure; the temporary is removed.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace openfab::exporter
