#include "core/openfl/std140_layout.h"

#include <algorithm>

namespace openfab::openfl {
namespace {

std::uint32_t roundUp(std::uint32_t v, std::uint32_t to) { return (v + to - 1) / to * to; }

}  // namespace

bool isTexture(const Type& type) {
  return type.isHandle(HandleKind::ImageTexture2D) || type.isHandle(HandleKind::ImageTexture3D);
}

std::uint32_t std140Alignment(const Type& type) {
  switch (type.kind()) {
    case Type::Kind::Numeric:
      if (type.isMatrix()) return 16;  // columns are vec4-aligned
      return type.rows() == 1 ? 4 : type.rows() == 2 ? 8 : 16;
    case Type::Kind::Array: return 16;
    case Type::Kind::Struct: {
      std::uint32_t a = 16;
      for (const StructField& f : type.structType()->fields) a = std::max(a, std140Alignment(f.type));
      return a;
    }
    default: return isTexture(type) ? 16 : 4;  // texture descriptor struct; Material: a uint palette slot
  }
}

std::uint32_t std140Size(const Type& type) {
  switch (type.kind()) {
    case Type::Kind::Numeric:
      if (type.isMatrix()) return 16u * static_cast<std::uint32_t>(type.cols());
      return 4u * static_cast<std::uint32_t>(type.rows());
    case Type::Kind::Array:
      return roundUp(std140Size(type.element()), 16) * static_cast<std::uint32_t>(type.arraySize());
    case Type::Kind::Struct: {
      std::uint32_t offset = 0;
      for (const StructField& f : type.structType()->fields)
        offset = roundUp(offset, std140Alignment(f.type)) + std140Size(f.type);
      return roundUp(offset, 16);
    }
    default: return isTexture(type) ? 32 : 4;  // OflTexture2D/3D: 5 or 6 uints, padded
  }
}

Std140Block std140Layout(const std::vector<VarDecl>& uniforms) {
  Std140Block block;
  std::uint32_t offset = 0;
  for (const VarDecl& u : uniforms) {
    if (u.type.isError()) continue;
    offset = roundUp(offset, std140Alignment(u.type));
    Std140Member m{&u, offset, std140Size(u.type), 0, 0};
    if (u.type.isArray()) m.arrayStride = roundUp(std140Size(u.type.element()), 16);
    if (u.type.isMatrix()) m.matrixStride = 16;
    block.members.push_back(m);
    offset += m.size;
  }
  block.size = roundUp(offset, 16);
  return block;
}

}  // namespace openfab::openfl
