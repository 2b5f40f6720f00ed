#pragma once
// Translates analyzed OpenFL into GLSL 4.50 source: declarations,
// statements and expressions, with `#line` mapping to the fablet. User
// names are prefixed (u_ values, f_ functions, m_ fields) so they can never
// collide with GLSL keywords, built-ins or the generated runtime.
#include <set>
#include <string>

#include "core/openfl/ast.h"
#include "core/openfl/glsl_text.h"

namespace openfab::openfl {

std::string glslValueName(const std::string& oflName);     // u_name
std::string glslFunctionName(const std::string& oflName);  // f_name
std::string glslFieldName(const std::string& oflName);     // m_name
// A float literal as GLSL reads it ("1" -> "1.0").
std::string glslFloatLiteral(const std::string& spelling);
// GLSL spelling of a type; handles map to the runtime's representation.
std::string glslType(const Type& type);
// " name[2][3]" for arrays, " name" otherwise.
std::string glslDeclarator(const Type& type, const std::string& name);

// The helper functions a phase body reaches, directly or indirectly.
std::set<const FunctionDecl*> reachableFunctions(const PhaseDecl& phase);

class GlslWriter {
 public:
  explicit GlslWriter(GlslText& out) : out_(out) {}

  // Structs, constants and the helpers in `functions`, in source order.
  void items(const FabletDecl& fablet, const std::set<const FunctionDecl*>& functions);
  // `signature` is the phase function's GLSL header, e.g. "vec3 ofl_surface(...)".
  void phaseFunction(const PhaseDecl& phase, const std::string& signature);

  std::string expression(const Expr& e) const;

 private:
  void function(const FunctionDecl& fn);
  void statement(const Stmt& s, int indent);
  void body(const Stmt& s, int indent);
  void line(const SourceRange& at, int indent, const std::string& text);
  std::string declaration(const VarDecl& d) const;
  std::string call(const Expr& e) const;
  std::string methodCall(const Expr& e) const;
  std::string arguments(const Expr& e, std::size_t from) const;

  GlslText& out_;
};

}  // namespace openfab::openfl
