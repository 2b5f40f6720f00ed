#include "core/openfl/builtin_functions.h"
#include "core/openfl/sema.h"
#include "core/openfl/sema_analyzer.h"
#include "core/openfl/varying_binding.h"

namespace openfab::openfl {
namespace {

// Large enough for lookup tables, small enough that a uniform buffer or
// a kernel's private memory can hold it.
constexpr long long kMaxArraySize = 4096;
// GLSL allows arrays of arrays; more than this many levels is no real fablet.
constexpr std::size_t kMaxArrayDimensions = 4;

bool alwaysReturns(const Stmt& s) {
  switch (s.kind) {
    case StmtKind::Return: return true;
    case StmtKind::Block:
      for (const StmtPtr& child : s.body)
        if (alwaysReturns(*child)) return true;
      return false;
    case StmtKind::If: return s.otherwise && alwaysReturns(*s.then) && alwaysReturns(*s.otherwise);
    case StmtKind::DoWhile: return alwaysReturns(*s.then);
    default: return false;
  }
}

}  // namespace

void analyze(FabletDecl& fablet, const StdlibCatalog& stdlib, Diagnostics& diagnostics) {
  Analyzer(fablet, stdlib, diagnostics).run();
}

void Analyzer::run() {
  scopes_.push();
  declareUniforms();
  for (const ItemRef& item : fablet_.order) {
    switch (item.kind) {
      case ItemKind::Constant: declareConstant(fablet_.constants[item.index], true); break;
      case ItemKind::Struct: declareStruct(*fablet_.structs[item.index]); break;
      case ItemKind::Function: analyzeFunction(*fablet_.functions[item.index]); break;
    }
  }
  if (!fablet_.surface.present && !fablet_.volume.present)
    error(fablet_.range, "fablet '" + fablet_.name + "' has neither a @Surface nor a @Volume phase");
  if (fablet_.surface.present) analyzePhase(fablet_.surface);
  if (fablet_.volume.present) analyzePhase(fablet_.volume);
  checkVaryingBindings(fablet_, diagnostics_);
}

Type Analyzer::resolveType(TypeSyntax& syntax) {
  Type type;
  if (auto builtin = builtinTypeNamed(syntax.name)) {
    type = *builtin;
  } else if (auto found = structs_.find(syntax.name); found != structs_.end()) {
    type = Type::structure(found->second->type.get());
  } else {
    error(syntax.range, "unknown type '" + syntax.name + "'");
    return Type::error();
  }
  if (syntax.arraySizes.size() > kMaxArrayDimensions) {
    error(syntax.range, "more than " + std::to_string(kMaxArrayDimensions) + " array dimensions");
    return Type::error();
  }
  // `float m[2][3]` is an array of two arrays of three floats.
  for (auto it = syntax.arraySizes.rbegin(); it != syntax.arraySizes.rend(); ++it) {
    expr(*it);
    std::optional<long long> size = constantInt(**it);
    if (!size) {
      error((*it)->range, "array size must be a constant integer expression");
      return Type::error();
    }
    if (*size < 1 || *size > kMaxArraySize) {
      error((*it)->range, "array size " + std::to_string(*size) + " is outside 1.." + std::to_string(kMaxArraySize));
      return Type::error();
    }
    if (type.isHandle()) {
      error(syntax.range, "arrays of " + type.name() + " are not supported");
      return Type::error();
    }
    type = Type::array(type, static_cast<int>(*size));
  }
  return type;
}

void Analyzer::checkHandleStorage(const Type& type, SourceRange where, const std::string& what, bool local) {
  if (type.isHandle(HandleKind::ImageTexture2D) || type.isHandle(HandleKind::ImageTexture3D)) {
    if (local) error(where, what + ": textures cannot be local variables; declare them in @uniform");
  }
}

void Analyzer::declareUniforms() {
  for (VarDecl& u : fablet_.uniforms) {
    u.type = resolveType(u.typeSyntax);
    if (u.type.isHandle(HandleKind::MaterialComposition) || u.type.isHandle(HandleKind::SurfaceAttributes) ||
        u.type.isHandle(HandleKind::VolumeAttributes)) {
      error(u.range, "uniform '" + u.name + "' cannot be a " + u.type.name() +
                         "; uniforms are numbers, arrays, structs, textures or materials");
    }
    if (u.type.isVoid()) error(u.range, "uniform '" + u.name + "' cannot be void");
    Symbol symbol{NameKind::Uniform, u.type, false, u.range, nullptr};
    if (!scopes_.declare(u.name, symbol)) error(u.range, "uniform '" + u.name + "' is declared twice");
  }
}

void Analyzer::declareConstant(VarDecl& decl, bool global) {
  decl.type = resolveType(decl.typeSyntax);
  if (decl.type.isHandle() || decl.type.isVoid()) {
    error(decl.range, "constant '" + decl.name + "' must be a number, array or struct, not " + decl.type.name());
    decl.type = Type::error();
  }
  if (decl.init) {
    expr(decl.init);
    coerce(decl.init, decl.type, "the initializer of constant '" + decl.name + "'");
    if (!isConstantExpression(*decl.init))
      error(decl.init->range, "constant '" + decl.name + "' must be initialized with a constant expression");
  }
  Symbol symbol{NameKind::Constant, decl.type, false, decl.range, &decl};
  if (!scopes_.declare(decl.name, symbol))
    error(decl.range, std::string(global ? "'" : "local '") + decl.name + "' is already declared in this scope");
}

void Analyzer::declareStruct(StructDecl& decl) {
  decl.type = std::make_unique<StructType>();
  decl.type->name = decl.name;
  if (builtinTypeNamed(decl.name) || structs_.count(decl.name)) error(decl.range, "type '" + decl.name + "' is already defined");
  for (VarDecl& field : decl.fields) {
    field.type = resolveType(field.typeSyntax);
    if (field.type.containsHandle() || field.type.isVoid())
      error(field.range, "struct field '" + field.name + "' cannot be " + field.type.name());
    if (decl.type->field(field.name)) error(field.range, "struct field '" + field.name + "' is declared twice");
    decl.type->fields.push_back({field.name, field.type});
  }
  structs_.emplace(decl.name, &decl);
}

void Analyzer::analyzeFunction(FunctionDecl& fn) {
  fn.returnType = resolveType(fn.returnSyntax);
  if (fn.returnType.isHandle(HandleKind::ImageTexture2D) || fn.returnType.isHandle(HandleKind::ImageTexture3D))
    error(fn.returnSyntax.range, "functions cannot return textures");
  if (isBuiltinFunction(fn.name) || fn.name == "distance")
    error(fn.range, "function '" + fn.name + "' would hide the built-in function of that name");
  else if (!stdlib_.named(fn.name).empty())
    error(fn.range, "function '" + fn.name + "' would hide the standard library function of that name");
  if (builtinTypeNamed(fn.name) || structs_.count(fn.name)) error(fn.range, "'" + fn.name + "' is a type name");
  scopes_.push();
  for (Param& p : fn.params) {
    p.type = resolveType(p.typeSyntax);
    if (p.type.isVoid()) error(p.range, "parameter '" + p.name + "' cannot be void");
    bool texture = p.type.isHandle(HandleKind::ImageTexture2D) || p.type.isHandle(HandleKind::ImageTexture3D);
    if (texture && p.direction != ParamDirection::In) error(p.range, "texture parameter '" + p.name + "' must be an input");
    if (p.type.isHandle(HandleKind::MaterialComposition) && !fn.uses.composition) {
      fn.uses.composition = true;
      fn.uses.firstComposition = p.range;
    }
    Symbol symbol{NameKind::Parameter, p.type, !texture, p.range, nullptr};
    if (!scopes_.declare(p.name, symbol)) error(p.range, "parameter '" + p.name + "' is declared twice");
  }
  if (fn.returnType.isHandle(HandleKind::MaterialComposition) && !fn.uses.composition) {
    fn.uses.composition = true;
    fn.uses.firstComposition = fn.range;
  }
  auto overloads = functions_.find(fn.name);
  for (const FunctionDecl* other : overloads == functions_.end() ? std::vector<const FunctionDecl*>{} : overloads->second) {
    bool same = other->params.size() == fn.params.size();
    for (std::size_t i = 0; same && i < fn.params.size(); ++i) same = other->params[i].type == fn.params[i].type;
    if (same) error(fn.range, "function '" + fn.name + "' is already defined with these parameter types");
  }
  function_ = &fn;
  uses_ = &fn.uses;
  returnType_ = fn.returnType;
  block(*fn.body, false);
  if (!fn.returnType.isVoid() && !fn.returnType.isError() && !alwaysReturns(*fn.body))
    error(fn.range, "function '" + fn.name + "' does not return a " + fn.returnType.name() + " on every path");
  function_ = nullptr;
  uses_ = nullptr;
  scopes_.pop();
  functions_[fn.name].push_back(&fn);
}

void Analyzer::analyzePhase(PhaseDecl& phase) {
  const char* phaseName = phase.phase == Phase::Surface ? "@Surface" : "@Volume";
  scopes_.push();
  checkVaryings(phase);
  phase_ = phase.phase;
  uses_ = &phase.uses;
  returnType_ = phase.phase == Phase::Surface ? Type::vector(ScalarKind::Float, 3)
                                              : Type::handle(HandleKind::MaterialComposition);
  block(*phase.body, false);
  if (!alwaysReturns(*phase.body)) {
    error(phase.range, std::string(phaseName) + " must return " +
                           (phase.phase == Phase::Surface ? "a float3 displacement" : "a MaterialComposition") +
                           " on every path");
  }
  phase_.reset();
  uses_ = nullptr;
  scopes_.pop();
}

void Analyzer::checkVaryings(PhaseDecl& phase) {
  bool surface = phase.phase == Phase::Surface;
  HandleKind own = surface ? HandleKind::SurfaceAttributes : HandleKind::VolumeAttributes;
  bool sawAttributes = false;
  for (Param& v : phase.varyings) {
    v.type = resolveType(v.typeSyntax);
    NameKind kind = surface ? NameKind::SurfaceVarying : NameKind::VolumeVarying;
    if (v.type.isHandle(own)) {
      if (sawAttributes) error(v.range, "only one " + v.type.name() + " varying is allowed");
      if (v.direction != ParamDirection::In || v.nearest) error(v.range, v.type.name() + " varying '" + v.name + "' is an input, without 'out' or '@nearest'");
      sawAttributes = true;
    } else if (!v.type.isError() && (!v.type.isNumeric() || v.type.isMatrix())) {
      error(v.typeSyntax.range, std::string(surface ? "@Surface" : "@Volume") + " varying '" + v.name + "' must be " +
                                    (surface ? "SurfaceAttributes" : "VolumeAttributes") +
                                    " or a scalar or vector, not " + v.type.name());
    } else if (surface) {
      if (v.nearest) error(v.range, "@nearest is for @Volume varyings; '" + v.name + "' is a @Surface varying");
      if (v.direction == ParamDirection::Inout) error(v.range, "varying '" + v.name + "' must be 'in' or 'out', not 'inout'");
    } else {
      if (v.direction != ParamDirection::In) error(v.range, "@Volume varying '" + v.name + "' cannot be 'out'; the volume phase outputs only its MaterialComposition");
      else if (!v.nearest && !v.type.isError()) error(v.range, "@Volume varying '" + v.name + "' must be @nearest: it is read from the nearest surface point");
    }
    Symbol symbol{kind, v.type, true, v.range, nullptr};
    if (!scopes_.declare(v.name, symbol)) error(v.range, "varying '" + v.name + "' is declared twice");
  }
}

}  // namespace openfab::openfl
