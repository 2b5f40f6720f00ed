#include "core/output/png_encode.h"

#include <png.h>
#include <zlib.h>

#include <stdexcept>
#include <string>

namespace openfab::output {
namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

[[noreturn]] void onError(png_structp, png_const_charp message) { throw std::runtime_error(std::string("libpng: ") + message); }

void onWarning(png_structp, png_const_charp) {}

}  // namespace

std::vector<std::uint8_t> encodePng(const PngFormat& format, const PngRowSource& rows) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  if (!png) throw std::runtime_error("libpng: cannot create writer");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp& p;
    png_infop& i;
    ~Guard() { png_destroy_write_struct(&p, &i); }
  } guard{png, info};
  if (!info) throw std::runtime_error("libpng: cannot create info");

  png_set_write_fn(png, &out, appendBytes, nullptr);
  png_set_IHDR(png, info, format.width, format.height, format.bitDepth,
               format.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, format.compression);
  // Slices are long runs of one colour. The Sub filter turns a run of RGB
  // triples into a run of zero bytes, and zlib's run-length strategy then
  // encodes it without hash-chain searches: several times faster than the
  // default strategy at level 1, and files about as small.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, format.channels == 3 ? PNG_FILTER_SUB : PNG_FILTER_NONE);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  const std::size_t rowBytes = format.bitDepth == 1 ? (std::size_t(format.width) + 7) / 8
                                                     : std::size_t(format.width) * format.channels * (format.bitDepth / 8);
  std::vector<std::uint8_t> row(rowBytes);
  for (int y = 0; y < format.height; ++y) {
    rows(y, row.data());
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  return out;
}

}  // namespace openfab::output
