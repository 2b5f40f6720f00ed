#pragma once
// The syntax tree of one OpenFL file. The parser builds it; semantic
// analysis fills in the `resolved`/`type` fields and inserts implicit
// conversions, after which the code generators only read it.
#include <memory>
#include <string>
#include <vector>

#include "core/openfl/source_file.h"
#include "core/openfl/token.h"
#include "core/openfl/types.h"

namespace openfab::openfl {

struct Expr;
struct Stmt;
struct FunctionDecl;
using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;

// A type as written: a name and optional array sizes (`float w[4]`).
struct TypeSyntax {
  std::string name;
  SourceRange range;
  std::vector<ExprPtr> arraySizes;
};

enum class ExprKind : std::uint8_t {
  IntLiteral, UintLiteral, FloatLiteral, BoolLiteral,
  Name,
  Unary,       // op args[0]
  Binary,      // args[0] op args[1]
  Assign,      // args[0] op= args[1]
  IncDec,      // ++x / x++ (postfix flag)
  Ternary,     // args[0] ? args[1] : args[2]
  Call,        // name(args...)
  MethodCall,  // args[0].name(args[1...])
  Member,      // args[0].name
  Index,       // args[0][args[1]]
  Conversion,  // inserted by sema: type(args[0])
};

// What a name or call refers to, decided by semantic analysis.
enum class NameKind : std::uint8_t {
  Unresolved, Local, Parameter, Uniform, Constant, SurfaceVarying, VolumeVarying,
};
enum class CallKind : std::uint8_t {
  Unresolved, Constructor, Builtin, UserFunction, Distance, HandleMethod,
};
enum class MemberKind : std::uint8_t { Unresolved, Swizzle, Field, Attribute };

struct Expr {
  ExprKind kind;
  SourceRange range;
  TokenKind op = TokenKind::End;
  bool postfix = false;
  std::string name;  // identifier, callee, member, method, or literal spelling
  std::vector<ExprPtr> args;

  // Filled by semantic analysis.
  Type type;
  bool assignable = false;
  NameKind nameKind = NameKind::Unresolved;
  CallKind callKind = CallKind::Unresolved;
  MemberKind memberKind = MemberKind::Unresolved;
  const FunctionDecl* function = nullptr;  // user function called
  std::string builtinGlsl;                 // GLSL function emitted for builtins
};

struct VarDecl {
  TypeSyntax typeSyntax;
  std::string name;
  SourceRange range;
  ExprPtr init;
  bool isConst = false;
  Type type;  // resolved
};

enum class StmtKind : std::uint8_t {
  Block, Declaration, Expression, If, For, While, DoWhile, Break, Continue, Return, Empty,
};

struct Stmt {
  StmtKind kind;
  SourceRange range;
  std::vector<StmtPtr> body;   // Block
  std::vector<VarDecl> decls;  // Declaration
  ExprPtr expr;                // Expression, Return value, loop/if condition
  ExprPtr step;                // For
  StmtPtr init;                // For
  StmtPtr then;                // If, loop bodies
  StmtPtr otherwise;           // If else
};

enum class ParamDirection : std::uint8_t { In, Out, Inout };

struct Param {
  TypeSyntax typeSyntax;
  std::string name;
  SourceRange range;
  ParamDirection direction = ParamDirection::In;
  bool nearest = false;  // @nearest volume varying
  Type type;
};

// Which phase-restricted features a function reaches, directly or through
// the functions it calls; used to reject e.g. distance() in @Surface.
struct PhaseUse {
  bool distance = false;         // volume only
  bool composition = false;      // volume only
  bool textures = false;         // samples a texture: surface kernels then need quads
  SourceRange firstDistance;
  SourceRange firstComposition;
};

struct FunctionDecl {
  TypeSyntax returnSyntax;
  std::string name;
  SourceRange range;
  std::vector<Param> params;
  StmtPtr body;
  Type returnType;
  PhaseUse uses;
};

struct StructDecl {
  std::string name;
  SourceRange range;
  std::vector<VarDecl> fields;
  std::unique_ptr<StructType> type;
};

enum class Phase : std::uint8_t { Surface, Volume };

struct PhaseDecl {
  bool present = false;
  Phase phase = Phase::Surface;
  SourceRange range;
  std::vector<Param> varyings;
  StmtPtr body;
  PhaseUse uses;  // including what the helpers it calls use
};

// Constants, structs and helpers in source order: like GLSL, OpenFL needs
// a name declared before its use, and code is emitted in this order.
enum class ItemKind : std::uint8_t { Constant, Struct, Function };
struct ItemRef {
  ItemKind kind;
  std::size_t index;
};

struct FabletDecl {
  std::string name;
  SourceRange range;
  std::vector<VarDecl> uniforms;
  std::vector<VarDecl> constants;
  std::vector<std::unique_ptr<StructDecl>> structs;
  std::vector<std::unique_ptr<FunctionDecl>> functions;
  std::vector<ItemRef> order;
  PhaseDecl surface;
  PhaseDecl volume;
};

}  // namespace openfab::openfl
