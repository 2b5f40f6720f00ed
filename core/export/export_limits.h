#pragma once
// Size limits of the formats we write, checked before the first byte so an
// absurd profile is refused with a message instead of failing half-way.
#include <cstdint>
#include <string>

#include "core/world/printer.h"

namespace openfab::exporter {

// libpng's default read limit (PNG_USER_WIDTH_MAX): a wider PNG is valid but
// most readers, OpenImageIO and PrusaSlicer included, refuse it.
inline constexpr int kMaxImageSide = 1000000;
// Pixels of one slice image; keeps a row-major layer addressable with int
// and a slice buffer below 2 GiB.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 31;
// lib3mf 1.8 NMR_MESH_MAXFACECOUNT / vertex count (32-bit indices in 3MF).
inline constexpr std::int64_t kMax3mfTriangles = 2147483646;
// Binary STL stores the triangle count as uint32.
inline constexpr std::int64_t kMaxStlTriangles = 4294967295;
// Layers of a print: slice file names and journals stay manageable.
inline constexpr int kMaxLayers = 10000000;

// Throws InputError naming `where` if an image of w x h pixels cannot be
// written in PNG by our readers' limits.
void checkImageSize(const std::string& where, std::int64_t width, std::int64_t height);

// Throws InputError naming `where` if the printer's build volume, at its
// resolution, has more voxels along an axis or per slice than we can write.
void checkPrintableVolume(const world::Printer& printer, const std::string& where);

}  // namespace openfab::exporter
