#include "core/openfl/types.h"

#include <array>
#include <utility>

namespace openfab::openfl {
namespace {

std::string scalarName(ScalarKind s) {
  switch (s) {
    case ScalarKind::Bool: return "bool";
    case ScalarKind::Int: return "int";
    case ScalarKind::Uint: return "uint";
    case ScalarKind::Float: return "float";
  }
  return "float";
}

std::string glslVectorPrefix(ScalarKind s) {
  switch (s) {
    case ScalarKind::Bool: return "bvec";
    case ScalarKind::Int: return "ivec";
    case ScalarKind::Uint: return "uvec";
    case ScalarKind::Float: return "vec";
  }
  return "vec";
}

constexpr std::pair<std::string_view, HandleKind> kHandles[] = {
    {"ImageTexture2D", HandleKind::ImageTexture2D},
    {"ImageTexture3D", HandleKind::ImageTexture3D},
    {"Material", HandleKind::Material},
    {"MaterialComposition", HandleKind::MaterialComposition},
    {"SurfaceAttributes", HandleKind::SurfaceAttributes},
    {"VolumeAttributes", HandleKind::VolumeAttributes},
};

// Rank in GLSL's implicit conversion order; a scalar converts to any
// kind of higher rank. bool never converts implicitly.
int rank(ScalarKind s) {
  switch (s) {
    case ScalarKind::Bool: return -1;
    case ScalarKind::Int: return 0;
    case ScalarKind::Uint: return 1;
    case ScalarKind::Float: return 2;
  }
  return -1;
}

bool scalarConvertible(ScalarKind from, ScalarKind to) {
  if (from == to) return true;
  return rank(from) >= 0 && rank(to) > rank(from);
}

}  // namespace

Type Type::voidType() {
  Type t;
  t.kind_ = Kind::Void;
  return t;
}

Type Type::vector(ScalarKind s, int size) {
  Type t;
  t.kind_ = Kind::Numeric;
  t.scalar_ = s;
  t.rows_ = static_cast<std::uint8_t>(size);
  return t;
}

Type Type::matrix(int size) {
  Type t = vector(ScalarKind::Float, size);
  t.cols_ = static_cast<std::uint8_t>(size);
  return t;
}

Type Type::handle(HandleKind h) {
  Type t;
  t.kind_ = Kind::Handle;
  t.handle_ = h;
  return t;
}

Type Type::structure(const StructType* s) {
  Type t;
  t.kind_ = Kind::Struct;
  t.struct_ = s;
  return t;
}

Type Type::array(const Type& element, int size) {
  Type t;
  t.kind_ = Kind::Array;
  t.element_ = std::make_shared<const Type>(element);
  t.arraySize_ = size;
  return t;
}

bool Type::containsHandle() const {
  switch (kind_) {
    case Kind::Handle: return true;
    case Kind::Array: return element_->containsHandle();
    case Kind::Struct:
      for (const StructField& f : struct_->fields)
        if (f.type.containsHandle()) return true;
      return false;
    default: return false;
  }
}

Type Type::withScalar(ScalarKind s) const {
  Type t = *this;
  t.scalar_ = s;
  return t;
}

Type Type::componentType() const {
  if (isMatrix()) return vector(ScalarKind::Float, rows_);
  return scalar(scalar_);
}

std::string Type::name() const {
  switch (kind_) {
    case Kind::Error: return "<error>";
    case Kind::Void: return "void";
    case Kind::Numeric: {
      std::string base = scalarName(scalar_);
      if (cols_ > 1) return base + std::to_string(rows_) + "x" + std::to_string(cols_);
      return rows_ > 1 ? base + std::to_string(rows_) : base;
    }
    case Kind::Handle:
      for (const auto& [n, h] : kHandles)
        if (h == handle_) return std::string(n);
      return "handle";
    case Kind::Struct: return struct_->name;
    case Kind::Array: return element_->name() + "[" + std::to_string(arraySize_) + "]";
  }
  return "<error>";
}

std::string Type::glslName() const {
  switch (kind_) {
    case Kind::Void: return "void";
    case Kind::Numeric:
      if (cols_ > 1) return "mat" + std::to_string(cols_);
      return rows_ > 1 ? glslVectorPrefix(scalar_) + std::to_string(rows_) : scalarName(scalar_);
    case Kind::Struct: return "u_" + struct_->name;
    case Kind::Array: return element_->glslName();
    default: return "<no glsl type>";
  }
}

bool operator==(const Type& a, const Type& b) {
  if (a.kind_ != b.kind_) return false;
  switch (a.kind_) {
    case Type::Kind::Numeric: return a.scalar_ == b.scalar_ && a.rows_ == b.rows_ && a.cols_ == b.cols_;
    case Type::Kind::Handle: return a.handle_ == b.handle_;
    case Type::Kind::Struct: return a.struct_ == b.struct_;
    case Type::Kind::Array: return a.arraySize_ == b.arraySize_ && *a.element_ == *b.element_;
    default: return true;
  }
}

const StructField* StructType::field(std::string_view n) const {
  for (const StructField& f : fields)
    if (f.name == n) return &f;
  return nullptr;
}

std::optional<Type> builtinTypeNamed(std::string_view name) {
  struct Scalar { std::string_view hlsl, glsl; ScalarKind kind; };
  static constexpr Scalar kScalars[] = {
      {"bool", "bvec", ScalarKind::Bool}, {"int", "ivec", ScalarKind::Int},
      {"uint", "uvec", ScalarKind::Uint}, {"float", "vec", ScalarKind::Float},
  };
  if (name == "void") return Type::voidType();
  for (const auto& [n, h] : kHandles)
    if (name == n) return Type::handle(h);
  for (const Scalar& s : kScalars) {
    if (name == s.hlsl) return Type::scalar(s.kind);
    for (int n = 2; n <= 4; ++n) {
      std::string digit = std::to_string(n);
      if (name == std::string(s.hlsl) + digit || name == std::string(s.glsl) + digit) return Type::vector(s.kind, n);
    }
  }
  for (int n = 2; n <= 4; ++n) {
    std::string digit = std::to_string(n);
    if (name == "float" + digit + "x" + digit || name == "mat" + digit) return Type::matrix(n);
  }
  return std::nullopt;
}

bool implicitlyConvertible(const Type& from, const Type& to) {
  if (from.isError() || to.isError()) return true;
  if (from == to) return true;
  if (!from.isNumeric() || !to.isNumeric()) return false;
  if (!scalarConvertible(from.scalarKind(), to.scalarKind())) return false;
  if (from.rows() == to.rows() && from.cols() == to.cols()) return true;
  return from.isScalar() && to.isVector();
}

}  // namespace openfab::openfl
