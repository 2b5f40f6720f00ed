#pragma once
// std140 offsets of the uniform block (GLSL 4.50 §7.6.2.2), which the
// engine needs to fill the buffer without a GLSL compiler at hand.
#include <cstdint>
#include <vector>

#include "core/openfl/ast.h"

namespace openfab::openfl {

struct Std140Member {
  const VarDecl* uniform;
  std::uint32_t offset;
  std::uint32_t size;         // bytes the member spans
  std::uint32_t arrayStride;  // 0 unless an array
  std::uint32_t matrixStride; // 0 unless a matrix (column stride)
};

struct Std140Block {
  std::vector<Std140Member> members;  // in declaration order
  std::uint32_t size = 0;             // rounded up to 16
};

std::uint32_t std140Alignment(const Type& type);
std::uint32_t std140Size(const Type& type);
bool isTexture(const Type& type);
// The uniform buffer holds every uniform: numbers as GLSL lays them out,
// materials as uint palette slots, textures as the standard library's
// OflTexture2D / OflTexture3D descriptors of the texel buffer.
Std140Block std140Layout(const std::vector<VarDecl>& uniforms);

}  // namespace openfab::openfl
