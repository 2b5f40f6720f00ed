#pragma once
// The OpenFL type system: GLSL's numeric types under HLSL-like names
// (float3 = vec3), constant-size arrays, structs, and the opaque handle
// types through which fablets reach textures, materials and the pipeline's
// per-point attributes.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace openfab::openfl {

enum class ScalarKind : std::uint8_t { Bool, Int, Uint, Float };

enum class HandleKind : std::uint8_t {
  ImageTexture2D,
  ImageTexture3D,
  Material,
  MaterialComposition,
  SurfaceAttributes,
  VolumeAttributes,
};

struct StructType;

class Type {
 public:
  enum class Kind : std::uint8_t { Error, Void, Numeric, Handle, Struct, Array };

  Type() = default;  // the error type: it converts to anything silently, so one mistake gives one message
  static Type error() { return {}; }
  static Type voidType();
  static Type scalar(ScalarKind s) { return vector(s, 1); }
  static Type vector(ScalarKind s, int size);
  static Type matrix(int size);  // float NxN
  static Type handle(HandleKind h);
  static Type structure(const StructType* s);
  static Type array(const Type& element, int size);

  Kind kind() const { return kind_; }
  bool isError() const { return kind_ == Kind::Error; }
  bool isVoid() const { return kind_ == Kind::Void; }
  bool isNumeric() const { return kind_ == Kind::Numeric; }
  bool isScalar() const { return isNumeric() && rows_ == 1 && cols_ == 1; }
  bool isVector() const { return isNumeric() && rows_ > 1 && cols_ == 1; }
  bool isMatrix() const { return isNumeric() && cols_ > 1; }
  bool isHandle() const { return kind_ == Kind::Handle; }
  bool isHandle(HandleKind h) const { return isHandle() && handle_ == h; }
  bool isArray() const { return kind_ == Kind::Array; }
  bool isStruct() const { return kind_ == Kind::Struct; }
  bool is(ScalarKind s) const { return isNumeric() && scalar_ == s; }
  bool isBoolScalar() const { return isScalar() && scalar_ == ScalarKind::Bool; }
  // Contains a handle anywhere: such values cannot be copied into buffers.
  bool containsHandle() const;

  ScalarKind scalarKind() const { return scalar_; }
  int rows() const { return rows_; }           // vector size, or matrix rows
  int cols() const { return cols_; }           // 1 except for matrices
  int components() const { return rows_ * cols_; }
  HandleKind handleKind() const { return handle_; }
  const StructType* structType() const { return struct_; }
  const Type& element() const { return *element_; }
  int arraySize() const { return arraySize_; }
  // The same shape with another scalar kind (bool3 -> float3).
  Type withScalar(ScalarKind s) const;
  // The type of one component (float3 -> float, float3x3 -> float3 column).
  Type componentType() const;

  std::string name() const;      // OpenFL spelling, for messages
  std::string glslName() const;  // GLSL spelling (arrays: element only)

  friend bool operator==(const Type& a, const Type& b);

 private:
  Kind kind_ = Kind::Error;
  ScalarKind scalar_ = ScalarKind::Float;
  std::uint8_t rows_ = 1;
  std::uint8_t cols_ = 1;
  HandleKind handle_ = HandleKind::Material;
  const StructType* struct_ = nullptr;
  std::shared_ptr<const Type> element_;
  int arraySize_ = 0;
};

struct StructField {
  std::string name;
  Type type;
};

struct StructType {
  std::string name;
  std::vector<StructField> fields;
  const StructField* field(std::string_view name) const;
};

// Built-in type names: bool, int, uint, float, float2..4, vec2..4, int2..4,
// ivec2..4, uint2..4, uvec2..4, bool2..4, bvec2..4, float2x2..float4x4,
// mat2..mat4, void and the handle types.
std::optional<Type> builtinTypeNamed(std::string_view name);

// GLSL's implicit conversions (int -> uint -> float, per component, same
// shape) plus HLSL's scalar-to-vector splat, which OpenFL also allows so
// that `return 0;` means "no displacement".
bool implicitlyConvertible(const Type& from, const Type& to);

}  // namespace openfab::openfl
