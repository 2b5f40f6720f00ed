#include "core/openfl/builtin_functions.h"
#include "core/openfl/handle_members.h"
#include "core/openfl/sema_analyzer.h"

namespace openfab::openfl {
namespace {

std::string typeList(const std::vector<ExprPtr>& args, std::size_t from = 0) {
  std::string s;
  for (std::size_t i = from; i < args.size(); ++i) s += (i > from ? ", " : "") + args[i]->type.name();
  return "(" + s + ")";
}

bool anyError(const std::vector<ExprPtr>& args, std::size_t from = 0) {
  for (std::size_t i = from; i < args.size(); ++i)
    if (args[i]->type.isError()) return true;
  return false;
}

// Picks the overload taking `args`: an exact match first, then one
// reached through implicit conversions (never for by-reference
// parameters, which need the exact type). -1 when there is none.
int chooseOverload(const std::vector<ExprPtr>& args, const std::vector<std::vector<Type>>& params,
                   const std::vector<std::vector<bool>>& byReference) {
  for (bool exact : {true, false}) {
    for (std::size_t c = 0; c < params.size(); ++c) {
      if (params[c].size() != args.size()) continue;
      bool ok = true;
      for (std::size_t i = 0; ok && i < args.size(); ++i) {
        bool strict = exact || byReference[c][i];
        ok = strict ? args[i]->type == params[c][i] : implicitlyConvertible(args[i]->type, params[c][i]);
      }
      if (ok) return static_cast<int>(c);
    }
  }
  return -1;
}

}  // namespace

void Analyzer::notePhaseUse(bool distance, SourceRange where) {
  if (!uses_) return;
  if (distance && !uses_->distance) {
    uses_->distance = true;
    uses_->firstDistance = where;
  }
  if (distance && phase_ == Phase::Surface)
    error(where, "distance() is only available in @Volume; the surface phase runs before the volume exists");
}

void Analyzer::mergeUses(const FunctionDecl& callee, SourceRange where) {
  if (!uses_) return;
  if (callee.uses.distance) {
    if (phase_ == Phase::Surface)
      error(where, "'" + callee.name + "' calls distance(), which is only available in @Volume");
    if (!uses_->distance) {
      uses_->distance = true;
      uses_->firstDistance = where;
    }
  }
  uses_->textures = uses_->textures || callee.uses.textures;
  if (callee.uses.composition) {
    if (phase_ == Phase::Surface)
      error(where, "'" + callee.name + "' uses MaterialComposition, which is only available in @Volume");
    if (!uses_->composition) {
      uses_->composition = true;
      uses_->firstComposition = where;
    }
  }
}

void Analyzer::call(ExprPtr& e) {
  for (ExprPtr& a : e->args) expr(a);
  e->type = Type::error();
  if (auto builtin = builtinTypeNamed(e->name)) return constructor(*e, *builtin);
  if (auto s = structs_.find(e->name); s != structs_.end()) return constructor(*e, Type::structure(s->second->type.get()));
  if (functions_.count(e->name)) return userCall(*e);
  if (function_ && e->name == function_->name) {
    error(e->range, "'" + e->name + "' calls itself; OpenFL, like GLSL, has no recursion");
    return;
  }
  if (e->name == "distance" && e->args.size() == 1) return distanceCall(*e);
  if (isBuiltinFunction(e->name)) {
    if (anyError(e->args)) return;
    std::vector<Type> types;
    for (const ExprPtr& a : e->args) types.push_back(a->type);
    std::optional<BuiltinMatch> match = matchBuiltin(e->name, types);
    if (!match) {
      error(e->range, "no overload of " + e->name + " takes " + typeList(e->args));
      return;
    }
    for (std::size_t i = 0; i < e->args.size(); ++i) coerce(e->args[i], match->parameters[i], "argument " + std::to_string(i + 1) + " of " + e->name);
    e->callKind = CallKind::Builtin;
    e->builtinGlsl = e->name;
    e->type = match->result;
    return;
  }
  if (!stdlib_.named(e->name).empty()) return stdlibCall(*e);
  for (HandleKind h : {HandleKind::ImageTexture2D, HandleKind::MaterialComposition}) {
    if (!handleMethods(h, e->name).empty()) {
      error(e->range, "'" + e->name + "' is a method of " + Type::handle(h).name() + "; call it as handle." + e->name + "(...)");
      return;
    }
  }
  error(e->range, "undefined function '" + e->name + "'");
}

void Analyzer::constructor(Expr& e, const Type& type) {
  e.callKind = CallKind::Constructor;
  if (anyError(e.args)) return;
  if (type.isHandle() || type.isVoid()) {
    error(e.range, "cannot construct a " + type.name() + (type.isHandle(HandleKind::MaterialComposition) ? "; declare 'MaterialComposition mc;' instead" : ""));
    return;
  }
  e.type = type;
  if (type.isStruct()) {
    const auto& fields = type.structType()->fields;
    if (e.args.size() != fields.size()) {
      error(e.range, type.name() + " has " + std::to_string(fields.size()) + " fields but the constructor has " + std::to_string(e.args.size()) + " arguments");
      return;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) coerce(e.args[i], fields[i].type, "field '" + fields[i].name + "' of " + type.name());
    return;
  }
  int components = 0;
  for (const ExprPtr& a : e.args) {
    if (!a->type.isNumeric()) {
      error(a->range, "cannot build a " + type.name() + " from a " + a->type.name());
      return;
    }
    components += a->type.components();
  }
  bool single = e.args.size() == 1;
  if (e.args.empty()) {
    error(e.range, type.name() + "() needs arguments");
  } else if (type.isScalar()) {
    if (!single) error(e.range, type.name() + "(...) takes one argument");
  } else if (type.isMatrix() && single && e.args[0]->type.isMatrix()) {
    // a matrix from a matrix of another size, as GLSL allows
  } else if (!single || !e.args[0]->type.isScalar()) {
    // Every argument must contribute: no trailing unused components.
    int needed = type.components();
    int before = components - e.args.back()->type.components();
    if (components < needed || before >= needed)
      error(e.range, type.name() + " needs " + std::to_string(needed) + " components, the arguments give " + std::to_string(components));
    if (type.isMatrix() && single) error(e.range, "a matrix is built from one scalar, a matrix, or its columns' components");
  }
}

void Analyzer::userCall(Expr& e) {
  if (anyError(e.args)) return;
  const std::vector<const FunctionDecl*>& candidates = functions_[e.name];
  std::vector<std::vector<Type>> params;
  std::vector<std::vector<bool>> byReference;
  for (const FunctionDecl* fn : candidates) {
    params.emplace_back();
    byReference.emplace_back();
    for (const Param& p : fn->params) {
      params.back().push_back(p.type);
      byReference.back().push_back(p.direction != ParamDirection::In);
    }
  }
  int chosenIndex = chooseOverload(e.args, params, byReference);
  if (chosenIndex < 0) {
    error(e.range, "no overload of '" + e.name + "' takes " + typeList(e.args));
    return;
  }
  const FunctionDecl* chosen = candidates[static_cast<std::size_t>(chosenIndex)];
  for (std::size_t i = 0; i < e.args.size(); ++i) {
    const Param& p = chosen->params[i];
    if (p.direction != ParamDirection::In) {
      if (!e.args[i]->assignable)
        error(e.args[i]->range, "argument " + std::to_string(i + 1) + " of '" + e.name + "' is an '" +
                                    (p.direction == ParamDirection::Out ? "out" : "inout") + "' parameter and needs a variable");
    } else {
      coerce(e.args[i], p.type, "argument " + std::to_string(i + 1) + " of '" + e.name + "'");
    }
  }
  e.callKind = CallKind::UserFunction;
  e.function = chosen;
  e.type = chosen->returnType;
  mergeUses(*chosen, e.range);
}

void Analyzer::stdlibCall(Expr& e) {
  if (anyError(e.args)) return;
  std::vector<const StdlibFunction*> candidates = stdlib_.named(e.name);
  std::vector<std::vector<Type>> params;
  std::vector<std::vector<bool>> byReference;
  for (const StdlibFunction* fn : candidates) {
    params.push_back(fn->parameters);
    byReference.emplace_back(fn->parameters.size(), false);
  }
  int chosenIndex = chooseOverload(e.args, params, byReference);
  if (chosenIndex < 0) {
    error(e.range, "no overload of standard library function '" + e.name + "' takes " + typeList(e.args));
    return;
  }
  const StdlibFunction& chosen = *candidates[static_cast<std::size_t>(chosenIndex)];
  for (std::size_t i = 0; i < e.args.size(); ++i)
    coerce(e.args[i], chosen.parameters[i], "argument " + std::to_string(i + 1) + " of " + e.name);
  e.callKind = CallKind::Builtin;
  e.builtinGlsl = chosen.glsl;
  e.type = chosen.result;
}

void Analyzer::distanceCall(Expr& e) {
  e.callKind = CallKind::Distance;
  e.type = Type::scalar(ScalarKind::Float);
  notePhaseUse(true, e.range);
  if (!e.args[0]->type.isError()) coerce(e.args[0], Type::vector(ScalarKind::Float, 3), "the argument of distance()");
}

void Analyzer::methodCall(Expr& e) {
  expr(e.args[0]);
  const Type receiver = e.args[0]->type;
  // Undeclared material names get their own message: forgetting to
  // declare a Material in @uniform is the common mistake here.
  for (std::size_t i = 1; i < e.args.size(); ++i) {
    Expr& a = *e.args[i];
    bool wantsMaterial = receiver.isHandle(HandleKind::MaterialComposition) && i == 1 && e.name != "Scale";
    if (wantsMaterial && a.kind == ExprKind::Name && !scopes_.lookup(a.name)) {
      error(a.range, "undeclared material '" + a.name + "'; declare it as 'Material " + a.name + ";' in @uniform");
      a.type = Type::error();
      a.nameKind = NameKind::Uniform;
      continue;
    }
    expr(e.args[i]);
  }
  e.type = Type::error();
  e.callKind = CallKind::HandleMethod;
  if (receiver.isError() || anyError(e.args, 1)) return;
  if (!receiver.isHandle()) {
    error(e.range, receiver.name() + " has no methods; '" + e.name + "' is not callable on it");
    return;
  }
  std::vector<const HandleMethod*> candidates = handleMethods(receiver.handleKind(), e.name);
  if (candidates.empty()) {
    error(e.range, receiver.name() + " has no method '" + e.name + "' (methods: " + handleMethodNames(receiver.handleKind()) + ")");
    return;
  }
  const HandleMethod* chosen = nullptr;
  for (const HandleMethod* m : candidates) {
    if (m->parameters.size() + 1 != e.args.size()) continue;
    bool ok = true;
    for (std::size_t i = 0; ok && i < m->parameters.size(); ++i) ok = implicitlyConvertible(e.args[i + 1]->type, m->parameters[i]);
    if (ok) {
      chosen = m;
      break;
    }
  }
  if (!chosen) {
    error(e.range, receiver.name() + "." + e.name + " does not take " + typeList(e.args, 1));
    return;
  }
  if (chosen->mutatesReceiver && !e.args[0]->assignable)
    error(e.range, receiver.name() + "." + e.name + " changes its receiver, which must be a variable");
  for (std::size_t i = 0; i < chosen->parameters.size(); ++i)
    coerce(e.args[i + 1], chosen->parameters[i], "argument " + std::to_string(i + 1) + " of " + e.name);
  e.builtinGlsl = std::string(chosen->glsl);
  e.type = chosen->result;
  if (chosen->sampledChannels > 0 && uses_) uses_->textures = true;
}

}  // namespace openfab::openfl
