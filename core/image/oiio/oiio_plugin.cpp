// The image plugin: image_plugin.h's table implemented with OpenImageIO.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "core/image/image_plugin.h"

namespace openfab::image {
namespace {

std::string readHeader(const std::string& path, ImageHeader& header) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  header = {spec.width, spec.height, spec.nchannels};
  return {};
}

std::string read8(const std::string& path, Image8& image) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  image.header = {spec.width, spec.height, spec.nchannels};
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return "the image is empty";
  image.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.pixels.data())) return in->geterror();
  return {};
}

std::string writeGray16Png(const std::string& path, int width, int height, const std::uint16_t* values) {
  auto out = OIIO::ImageOutput::create("png");
  if (!out) return OIIO::geterror();
  const OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::UINT16);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT16, values) || !out->close()) return out->geterror();
  return {};
}

std::string writePng(const std::string& path, const Canvas& canvas) {
  OIIO::ImageBuf img(OIIO::ImageSpec(canvas.width, canvas.height, 3, OIIO::TypeDesc::UINT8));
  const float background[3] = {canvas.background.r, canvas.background.g, canvas.background.b};
  OIIO::ImageBufAlgo::fill(img, background);
  for (const DrawOp& op : canvas.ops) {
    const float c[3] = {op.colour.r, op.colour.g, op.colour.b};
    switch (op.kind) {
      case DrawOp::Kind::Line: OIIO::ImageBufAlgo::render_line(img, op.x0, op.y0, op.x1, op.y1, c); break;
      case DrawOp::Kind::Box: OIIO::ImageBufAlgo::render_box(img, op.x0, op.y0, op.x1, op.y1, c); break;
      case DrawOp::Kind::FilledBox: OIIO::ImageBufAlgo::render_box(img, op.x0, op.y0, op.x1, op.y1, c, true); break;
      case DrawOp::Kind::Text:
        if (!OIIO::ImageBufAlgo::render_text(img, op.x0, op.y0, op.text, op.textSize, "DejaVuSans", c))
          return "cannot draw text (is fonts-dejavu-core installed?): " + img.geterror();
        break;
    }
  }
  if (!img.write(path, OIIO::TypeUnknown, "png")) return img.geterror();
  return {};
}

const PluginApi kApi{kPluginAbi, readHeader, read8, writeGray16Png, writePng};

}  // namespace
}  // namespace openfab::image

extern "C" __attribute__((visibility("default"))) const openfab::image::PluginApi* openfab_image_plugin() {
  return &openfab::image::kApi;
}
