#include "core/export/export_sink.h"

#include <fstream>
#include <vector>

#include <zlib.h>

#include "core/common/checksum.h"
#include "core/common/error.h"

namespace openfab::exporter {

nlohmann::json toJson(const WrittenFile& file) {
  return {{"name", file.name}, {"bytes", file.bytes}, {"crc32", crc32Hex(file.crc32)}};
}

WrittenFile describeFile(const std::filesystem::path& root, const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot read back written file");
  WrittenFile out;
  out.name = std::filesystem::relative(file, root).generic_string();
  std::vector<char> chunk(1 << 20);
  uLong crc = ::crc32(0L, Z_NULL, 0);
  while (in) {
    in.read(chunk.data(), std::streamsize(chunk.size()));
    const auto n = in.gcount();
    crc = ::crc32(crc, reinterpret_cast<const Bytef*>(chunk.data()), uInt(n));
    out.bytes += std::uint64_t(n);
  }
  out.crc32 = std::uint32_t(crc);
  return out;
}

void createOutputFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir.string(), "cannot create output folder: " +
                                       (ec ? ec.message() : std::string("a file of that name exists")));
}

}  // namespace openfab::exporter
