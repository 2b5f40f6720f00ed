#include "core/export/sl1_package.h"

#include <zip.h>

#include <iomanip>
#include <sstream>

#include "core/common/error.h"
#include "core/export/staged_file.h"

namespace openfab::exporter {
namespace {

constexpr time_t kEntryTime = 946684800;  // 2000-01-01: reproducible zips

class ZipWriter {
 public:
  explicit ZipWriter(const std::filesystem::path& path, const std::filesystem::path& target)
      : target_(target) {
    int error = 0;
    zip_ = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (!zip_) {
      zip_error_t e;
      zip_error_init_with_code(&e, error);
      const std::string message = zip_error_strerror(&e);
      zip_error_fini(&e);
      throw InputError(target_.string(), "cannot create zip: " + message);
    }
  }
  ~ZipWriter() {
    if (zip_) zip_discard(zip_);
  }
  void add(const std::string& name, zip_source_t* source, bool compress) {
    if (!source) fail("cannot add " + name);
    const zip_int64_t index = zip_file_add(zip_, name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      fail("cannot add " + name);
    }
    zip_set_file_compression(zip_, zip_uint64_t(index), compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
    zip_file_set_mtime(zip_, zip_uint64_t(index), kEntryTime, 0);
  }
  void addBuffer(const std::string& name, const void* data, std::size_t size, bool compress) {
    add(name, zip_source_buffer(zip_, data, size, 0), compress);
  }
  void addFile(const std::string& name, const std::filesystem::path& file) {
    // PNG data is already deflated; storing it keeps packaging fast.
    add(name, zip_source_file(zip_, file.c_str(), 0, -1), false);
  }
  void close() {
    if (zip_close(zip_) != 0) fail("cannot write zip");
    zip_ = nullptr;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw InputError(target_.string(), what + ": " + zip_strerror(zip_));
  }
  std::filesystem::path target_;
  zip_t* zip_ = nullptr;
};

}  // namespace

void writeSl1Package(const std::filesystem::path& path, const Sl1Contents& contents) {
  StagedFile staged(path);
  {
    ZipWriter zip(staged.tempPath(), path);
    zip.addBuffer("config.ini", contents.configIni.data(), contents.configIni.size(), true);
    for (const auto& layer : contents.layerFiles) zip.addFile(layer.filename().string(), layer);
    zip.addBuffer("thumbnail/thumbnail400x400.png", contents.thumbnailPng.data(), contents.thumbnailPng.size(),
                  false);
    zip.close();
  }
  staged.commit();
}

std::string sl1ConfigIni(const Sl1Settings& s) {
  std::ostringstream ini;
  ini << std::setprecision(6);
  ini << "action = print\n"
      << "jobDir = " << s.jobName << "\n"
      << "expTime = " << s.exposureSeconds << "\n"
      << "expTimeFirst = " << s.firstExposureSeconds << "\n"
      << "numFade = " << s.fadeLayers << "\n"
      << "layerHeight = " << s.layerHeightMm << "\n"
      << "numFast = " << s.layerCount << "\n"
      << "numSlow = 0\n"
      << "materialName = " << s.materialName << "\n"
      << "printerModel = " << s.printerName << "\n"
      << "printerProfile = " << s.printerName << "\n"
      << "printProfile = openfab\n"
      << "usedMaterial = " << s.usedMaterialMl << "\n"
      << "display_pixels_x = " << s.displayPixelsX << "\n"
      << "display_pixels_y = " << s.displayPixelsY << "\n"
      << "display_width = " << s.displayWidthMm << "\n"
      << "display_height = " << s.displayHeightMm << "\n";
  return ini.str();
}

}  // namespace openfab::exporter
