#include "core/openfl/distance_band.h"

#include "core/openfl/band_expression.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace openfab::openfl {
namespace {

using nlohmann::json;
using band::apply;
using band::constant;

// ---- What a value is, as a function of the distance d.

enum class Dep : std::uint8_t {
  Free,       // independent of d
  Affine,     // a d + b, a and b uniform-only
  AbsAffine,  // |a d + b|
  Flat,       // constant beyond every threshold
  Raw,        // anything else
};

struct Value {
  Dep dep = Dep::Free;
  json expr;                     // Free: the uniform-only expression, if it is one
  json a, b;                     // Affine, AbsAffine
  std::vector<json> thresholds;  // Flat: distances where the value may change
  bool steps = false;            // Flat: and constant between them (comparisons only)
  // Flat conditions: their value beyond every threshold, deeper inside
  // than all of them, when it is known. A choice it decides there no
  // longer depends on what the other side depends on, whatever that is
  // (a @nearest varying, the raw distance): `face == FRONT &&
  // abs(distance(p)) <= depth` is false beyond the depth.
  std::optional<bool> beyond;
  bool attributes = false;       // Free: the VolumeAttributes handle
  bool voxelCenter = false;      // Free: equal to attr.voxelCenter
  // Which assignment a variable's value comes from (0: a temporary): two
  // values with the same kind need not be the same number, two reads of
  // one assignment are.
  std::uint64_t version = 0;
  bool operator==(const Value&) const = default;
};

// Whether the kind alone fixes the number (for a given d and uniforms).
bool determinesValue(const Value& v) {
  return (v.dep == Dep::Free && !v.expr.is_null()) || v.dep == Dep::Affine || v.dep == Dep::AbsAffine;
}

bool sameKind(Value a, Value b) {
  a.version = b.version = 0;
  return a == b;
}

Value ofKind(Dep dep) {
  Value v;
  v.dep = dep;
  return v;
}
Value raw() { return ofKind(Dep::Raw); }
Value uniformOnly(json e) {
  Value v;
  v.expr = std::move(e);
  return v;
}
Value affine(json a, json b, Dep dep = Dep::Affine) {
  if (a.is_null() || b.is_null()) return raw();
  Value v = ofKind(dep);
  v.a = std::move(a);
  v.b = std::move(b);
  return v;
}
bool isUniformOnly(const Value& v) { return v.dep == Dep::Free && !v.expr.is_null(); }
bool isDistanceShaped(const Value& v) { return v.dep == Dep::Affine || v.dep == Dep::AbsAffine; }

Value flat(std::vector<json> thresholds, bool steps) {
  // A threshold given up (too long) leaves nothing to bound.
  for (const json& t : thresholds)
    if (t.is_null()) return raw();
  std::sort(thresholds.begin(), thresholds.end(), [](const json& x, const json& y) { return x.dump() < y.dump(); });
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  Value v = ofKind(Dep::Flat);
  v.thresholds = std::move(thresholds);
  v.steps = steps;
  return v;
}

// A value computed from both: d-shaped values turn into anything.
Value combine(const Value& x, const Value& y) {
  if (x.dep == Dep::Raw || y.dep == Dep::Raw || isDistanceShaped(x) || isDistanceShaped(y)) return raw();
  if (x.dep == Dep::Free && y.dep == Dep::Free) return {};
  std::vector<json> t = x.thresholds;
  t.insert(t.end(), y.thresholds.begin(), y.thresholds.end());
  // A function of step functions of d is one too.
  return flat(std::move(t), (x.dep == Dep::Free || x.steps) && (y.dep == Dep::Free || y.steps));
}

// One of the two, chosen independently of d.
Value join(const Value& x, const Value& y) {
  if (sameKind(x, y)) {
    Value v = x;
    v.version = x.version == y.version ? x.version : 0;
    return v;
  }
  return combine(x, y);
}

// What is left of `usual` (a value that is anything) where `condition`
// is known beyond the thresholds: there the value is `kept`, and if that
// is constant beyond its own thresholds, so is the value beyond all of
// them. Between them it stays anything: no steps.
Value guarded(const Value& condition, const Value& kept, Value usual) {
  if (usual.dep != Dep::Raw || condition.dep != Dep::Flat || !condition.beyond) return usual;
  if (kept.dep != Dep::Free && kept.dep != Dep::Flat) return usual;
  std::vector<json> t = condition.thresholds;
  t.insert(t.end(), kept.thresholds.begin(), kept.thresholds.end());
  Value v = flat(std::move(t), false);
  if (v.dep == Dep::Flat && kept.dep == Dep::Flat) v.beyond = kept.beyond;
  return v;
}

// `whenTrue` or `whenFalse`, chosen by `condition`.
Value select(const Value& condition, const Value& whenTrue, const Value& whenFalse) {
  if (sameKind(whenTrue, whenFalse) &&
      (determinesValue(whenTrue) || (whenTrue.version != 0 && whenTrue.version == whenFalse.version)))
    return whenTrue;
  if (condition.dep == Dep::Free) return join(whenTrue, whenFalse);
  const Value& kept = condition.beyond.value_or(false) ? whenTrue : whenFalse;
  return guarded(condition, kept, combine(condition, join(whenTrue, whenFalse)));
}

// Where a d + b crosses `limit`.
json crossing(const Value& v, const json& limit) { return apply("div", {apply("sub", {limit, v.b}), v.a}); }

bool isComparison(TokenKind op) {
  return op == TokenKind::Less || op == TokenKind::Greater || op == TokenKind::LessEq || op == TokenKind::GreaterEq ||
         op == TokenKind::EqEq || op == TokenKind::NotEq;
}

// The comparison `x op limit` for x far above every limit (up) or far
// below.
bool comparedFar(TokenKind op, bool up) {
  switch (op) {
    case TokenKind::Greater:
    case TokenKind::GreaterEq: return up;
    case TokenKind::Less:
    case TokenKind::LessEq: return !up;
    case TokenKind::NotEq: return true;
    default: return false;  // EqEq
  }
}

// The comparison `limit op x` as `x op' limit`.
TokenKind mirrored(TokenKind op) {
  switch (op) {
    case TokenKind::Less: return TokenKind::Greater;
    case TokenKind::Greater: return TokenKind::Less;
    case TokenKind::LessEq: return TokenKind::GreaterEq;
    case TokenKind::GreaterEq: return TokenKind::LessEq;
    default: return op;
  }
}

// `v` (a function of d) against the uniform-only `limit`, as `v op limit`.
// Beyond the crossings, deep inside (d towards minus infinity), |a d + b|
// grows without bound and a d + b goes the way of -a, when a's sign is
// known without uniforms (a zero a crosses nowhere: no band at all).
Value compared(const Value& v, const Value& limit, TokenKind op) {
  if (!isUniformOnly(limit) || !isDistanceShaped(v)) return combine(v, limit);
  Value c = v.dep == Dep::Affine
                ? flat({crossing(v, limit.expr)}, true)
                : flat({crossing(v, limit.expr), crossing(v, apply("neg", {limit.expr}))}, true);
  if (c.dep != Dep::Flat) return c;
  if (v.dep == Dep::AbsAffine) {
    c.beyond = comparedFar(op, true);
  } else if (std::optional<double> a = band::evaluate(v.a, [](const std::string&) { return std::nullopt; });
             a && *a != 0) {
    c.beyond = comparedFar(op, *a < 0);
  }
  return c;
}

// `x && y` (or `x || y`) of two values, where the side that decides it
// beyond the thresholds makes it known there.
Value logical(TokenKind op, const Value& x, const Value& y) {
  const bool decides = op == TokenKind::PipePipe;  // the value that decides alone
  Value v = combine(x, y);
  for (const Value* side : {&x, &y})
    if (side->dep == Dep::Flat && side->beyond == decides) {
      v = guarded(*side, *side, v);
      if (v.dep == Dep::Flat) v.beyond = decides;
      return v;
    }
  if (v.dep == Dep::Flat && x.dep == Dep::Flat && y.dep == Dep::Flat && x.beyond && y.beyond) v.beyond = !decides;
  return v;
}

// `!v`: for a condition known beyond its thresholds, known the other way.
Value negated(Value v) {
  if (v.dep == Dep::Flat && v.beyond) v.beyond = !*v.beyond;
  v.version = 0;  // another number than v's
  return v;
}

struct Frame {
  std::map<std::string, Value> vars;
  Value entryControl;  // the conditions the frame's code runs under
};

struct GiveUp {};

class Interpreter {
 public:
  explicit Interpreter(const FabletDecl& fablet) : fablet_(fablet) {
    scopes_.emplace_back();
    for (const VarDecl& c : fablet.constants) declare(c.name, c.init ? expr(*c.init) : Value{});
  }

  // The dependence of the volume phase's result on distance().
  Value volume() {
    scopes_.emplace_back();
    for (const Param& p : fablet_.volume.varyings) {
      Value v = p.nearest ? raw() : Value{};
      v.attributes = p.type.isHandle(HandleKind::VolumeAttributes);
      declare(p.name, v);
    }
    stmt(*fablet_.volume.body);
    return join(result_.value_or(Value{}), loops_);
  }

 private:
  void declare(const std::string& name, Value v) {
    v.version = ++versions_;
    scopes_.back().vars[name] = std::move(v);
  }

  // The innermost variable `name`, and the conditions its scope runs under.
  Value* find(const std::string& name, const Value** entryControl = nullptr) {
    for (auto f = scopes_.rbegin(); f != scopes_.rend(); ++f)
      if (auto it = f->vars.find(name); it != f->vars.end()) {
        if (entryControl) *entryControl = &f->entryControl;
        return &it->second;
      }
    return nullptr;
  }

  // Stores into the variable under `target` (a name, a field, an
  // element): whole names take the value, parts join it with the rest.
  // Code that runs under more conditions than the variable's scope makes
  // its value depend on them too.
  void store(const Expr& target, const Value& v) {
    const Expr* root = &target;
    Value part = v;
    while (root->kind != ExprKind::Name) {
      if (root->args.empty()) return;
      if (root->kind == ExprKind::Index) part = combine(part, expr(*root->args[1]));
      root = root->args[0].get();
    }
    const Value* entryControl = nullptr;
    Value* var = find(root->name, &entryControl);
    if (!var) return;  // uniforms and constants cannot be assigned
    Value next = root == &target ? part : join(*var, part);
    if (!(control_ == *entryControl))
      next = guarded(control_, control_.beyond.value_or(false) ? next : *var, combine(control_, join(*var, next)));
    next.version = ++versions_;
    *var = next;
  }

  Value literal(const Expr& e) {
    if (e.kind == ExprKind::FloatLiteral) return uniformOnly(constant(std::strtod(e.name.c_str(), nullptr)));
    return uniformOnly(constant(static_cast<double>(std::strtoll(e.name.c_str(), nullptr, 0))));
  }

  Value name(const Expr& e) {
    if (e.nameKind == NameKind::Uniform) return e.type.isScalar() ? uniformOnly({{"uniform", e.name}}) : Value{};
    if (Value* v = find(e.name)) return *v;
    return raw();
  }

  Value unary(const Expr& e) {
    Value v = expr(*e.args[0]);
    if (e.op == TokenKind::Plus) return v;
    if (e.op == TokenKind::Bang && v.dep == Dep::Flat) return negated(v);
    if (e.op != TokenKind::Minus) return combine(v, {});
    if (v.dep == Dep::Affine) return affine(apply("neg", {v.a}), apply("neg", {v.b}));
    if (isUniformOnly(v)) return uniformOnly(apply("neg", {v.expr}));
    return combine(v, {});
  }

  static Value arithmetic(TokenKind op, const Value& l, const Value& r) {
    const char* name = op == TokenKind::Plus ? "add" : op == TokenKind::Minus ? "sub" : op == TokenKind::Star ? "mul"
                       : op == TokenKind::Slash ? "div" : nullptr;
    if (!name) return combine(l, r);
    const std::string n = name;
    if (isUniformOnly(l) && isUniformOnly(r)) return uniformOnly(apply(n, {l.expr, r.expr}));
    if (l.dep == Dep::Affine && r.dep == Dep::Affine && (n == "add" || n == "sub"))
      return affine(apply(n, {l.a, r.a}), apply(n, {l.b, r.b}));
    if (l.dep == Dep::Affine && isUniformOnly(r)) {
      if (n == "add" || n == "sub") return affine(l.a, apply(n, {l.b, r.expr}));
      return affine(apply(n, {l.a, r.expr}), apply(n, {l.b, r.expr}));
    }
    if (isUniformOnly(l) && r.dep == Dep::Affine) {
      if (n == "add") return affine(r.a, apply("add", {l.expr, r.b}));
      if (n == "sub") return affine(apply("neg", {r.a}), apply("sub", {l.expr, r.b}));
      if (n == "mul") return affine(apply("mul", {l.expr, r.a}), apply("mul", {l.expr, r.b}));
    }
    return combine(l, r);
  }

  Value binary(const Expr& e) {
    Value l = expr(*e.args[0]);
    if (e.op == TokenKind::AmpAmp || e.op == TokenKind::PipePipe) {
      // The right side runs only when the left does not decide: && on
      // true, || on false.
      const Value runs = e.op == TokenKind::AmpAmp ? l : negated(l);
      Value r = conditionally(runs, [&] { return expr(*e.args[1]); });
      return logical(e.op, l, r);
    }
    Value r = expr(*e.args[1]);
    if (isComparison(e.op)) {
      if (isDistanceShaped(l)) return compared(l, r, e.op);
      if (isDistanceShaped(r)) return compared(r, l, mirrored(e.op));
      return combine(l, r);
    }
    return e.type.isScalar() ? arithmetic(e.op, l, r) : combine(l, r);
  }

  static TokenKind arithmeticOf(TokenKind assign) {
    switch (assign) {
      case TokenKind::PlusAssign: return TokenKind::Plus;
      case TokenKind::MinusAssign: return TokenKind::Minus;
      case TokenKind::StarAssign: return TokenKind::Star;
      case TokenKind::SlashAssign: return TokenKind::Slash;
      default: return TokenKind::Percent;  // the rest combine
    }
  }

  Value assign(const Expr& e) {
    Value v = expr(*e.args[1]);
    if (e.op != TokenKind::Assign) {
      Value old = expr(*e.args[0]);
      v = e.args[0]->type.isScalar() ? arithmetic(arithmeticOf(e.op), old, v) : combine(old, v);
    }
    store(*e.args[0], v);
    return v;
  }

  Value incDec(const Expr& e) {
    Value old = expr(*e.args[0]);
    Value next = arithmetic(e.op == TokenKind::PlusPlus ? TokenKind::Plus : TokenKind::Minus, old, uniformOnly(constant(1)));
    store(*e.args[0], next);
    return e.postfix ? old : next;
  }

  // Runs `f` as code that runs only when `condition` says so: what it
  // assigns becomes a choice by the condition.
  template <typename F>
  Value conditionally(const Value& condition, F f) {
    std::vector<Frame> before = scopes_;
    Value v = f();
    mergeInto(condition, before);
    return v;
  }

  // scopes_ holds the way through when `condition` holds, `other` the
  // way when it does not (same frames).
  void mergeInto(const Value& condition, const std::vector<Frame>& other) {
    for (std::size_t i = 0; i < scopes_.size() && i < other.size(); ++i)
      for (auto& [name, v] : scopes_[i].vars)
        if (auto it = other[i].vars.find(name); it != other[i].vars.end()) {
          Value merged = select(condition, v, it->second);
          if (!(merged == v)) merged.version = ++versions_;
          v = merged;
        }
  }

  Value ternary(const Expr& e) {
    Value c = expr(*e.args[0]);
    std::vector<Frame> before = scopes_;
    Value x = expr(*e.args[1]);
    std::vector<Frame> afterX = scopes_;
    scopes_ = before;
    Value y = expr(*e.args[2]);
    mergeInto(negated(c), afterX);
    return select(c, x, y);
  }

  Value builtin(const Expr& e, const std::vector<Value>& a) {
    const std::string& f = e.name;
    if (a.size() == 1 && f == "abs") {
      if (a[0].dep == Dep::Affine) return affine(a[0].a, a[0].b, Dep::AbsAffine);
      if (isUniformOnly(a[0])) return uniformOnly(apply("abs", {a[0].expr}));
    }
    if (a.size() == 2 && (f == "min" || f == "max") && isUniformOnly(a[0]) && isUniformOnly(a[1]))
      return uniformOnly(apply(f, {a[0].expr, a[1].expr}));
    // Ramps of a d + b with uniform-only limits are constant beyond them.
    auto ramp = [&](const Value& x, const Value& lo, const Value& hi) {
      if (x.dep != Dep::Affine || !isUniformOnly(lo) || !isUniformOnly(hi)) return raw();
      return flat({crossing(x, lo.expr), crossing(x, hi.expr)}, f == "step");
    };
    if (a.size() == 1 && f == "saturate" && a[0].dep == Dep::Affine)
      return ramp(a[0], uniformOnly(constant(0)), uniformOnly(constant(1)));
    if (a.size() == 3 && f == "clamp" && a[0].dep == Dep::Affine) return ramp(a[0], a[1], a[2]);
    if (a.size() == 3 && f == "smoothstep" && a[2].dep == Dep::Affine) return ramp(a[2], a[0], a[1]);
    if (a.size() == 2 && f == "step" && a[1].dep == Dep::Affine) return ramp(a[1], a[0], a[0]);
    Value v;
    for (const Value& x : a) v = combine(v, x);
    return v;
  }

  Value userCall(const Expr& e, const std::vector<Value>& args) {
    const FunctionDecl& f = *e.function;
    if (depth_ > 64) return raw();  // GLSL has no recursion; a guard all the same
    std::vector<Frame> callerScopes = {scopes_.front()};
    std::swap(scopes_, callerScopes);
    Value callerControl = control_;
    std::optional<Value> callerResult = result_;
    control_ = {};
    result_.reset();
    scopes_.emplace_back();
    for (std::size_t i = 0; i < f.params.size() && i < args.size(); ++i)
      declare(f.params[i].name, f.params[i].direction == ParamDirection::Out ? Value{} : args[i]);
    ++depth_;
    stmt(*f.body);
    --depth_;
    std::vector<Value> outs;
    for (const Param& p : f.params) outs.push_back(scopes_.back().vars[p.name]);
    Value returned = result_.value_or(Value{});
    std::swap(scopes_, callerScopes);
    control_ = callerControl;
    result_ = callerResult;
    for (std::size_t i = 0; i < f.params.size() && i < e.args.size(); ++i)
      if (f.params[i].direction != ParamDirection::In) store(*e.args[i], outs[i]);
    return returned;
  }

  Value call(const Expr& e) {
    std::vector<Value> args;
    for (const ExprPtr& a : e.args) args.push_back(expr(*a));
    switch (e.callKind) {
      case CallKind::Distance:
        return args.size() == 1 && args[0].voxelCenter ? affine(constant(1), constant(0)) : raw();
      case CallKind::UserFunction: return e.function ? userCall(e, args) : raw();
      case CallKind::Builtin: return builtin(e, args);
      case CallKind::Constructor:
        if (args.size() == 1) return converted(args[0], e.args[0]->type, e.type);
        break;
      default: break;
    }
    Value v;
    for (const Value& x : args) v = combine(v, x);
    return v;
  }

  Value methodCall(const Expr& e) {
    Value v;
    for (const ExprPtr& a : e.args) v = combine(v, expr(*a));
    // Methods of a composition change it (Set, Add, Scale...).
    if (e.args[0]->type.isHandle(HandleKind::MaterialComposition)) store(*e.args[0], v);
    return v;
  }

  Value member(const Expr& e) {
    Value base = expr(*e.args[0]);
    if (base.attributes && base.dep == Dep::Free && e.name == "voxelCenter") {
      Value v;
      v.voxelCenter = true;
      return v;
    }
    return combine(base, {});
  }

  // `v` of type `from` as a `to` (a conversion or a one-argument
  // constructor).
  static Value converted(const Value& v, const Type& from, const Type& to) {
    if (from == to) return v;
    if (isUniformOnly(v) && to.isScalar() && to.is(ScalarKind::Float) && from.isScalar() && !from.is(ScalarKind::Bool))
      return v;  // int to float: the same number
    return combine(v, {});
  }

  Value expr(const Expr& e) {
    switch (e.kind) {
      case ExprKind::IntLiteral:
      case ExprKind::UintLiteral:
      case ExprKind::FloatLiteral: return literal(e);
      case ExprKind::BoolLiteral: return {};
      case ExprKind::Name: return name(e);
      case ExprKind::Unary: return unary(e);
      case ExprKind::Binary: return binary(e);
      case ExprKind::Assign: return assign(e);
      case ExprKind::IncDec: return incDec(e);
      case ExprKind::Ternary: return ternary(e);
      case ExprKind::Call: return call(e);
      case ExprKind::MethodCall: return methodCall(e);
      case ExprKind::Member: return member(e);
      case ExprKind::Index: return combine(expr(*e.args[0]), expr(*e.args[1]));
      case ExprKind::Conversion: return converted(expr(*e.args[0]), e.args[0]->type, e.type);
    }
    return raw();
  }

  void pushScope() {
    scopes_.emplace_back();
    scopes_.back().entryControl = control_;
  }

  // Returns whether the statement may leave its block early (return,
  // break, continue): what follows then runs under its conditions.
  bool stmt(const Stmt& s) {
    // Loops are iterated to a fixed point, nested loops multiply: past a
    // budget the analysis gives up (no band) rather than take long.
    if (++steps_ > kMaxSteps) throw GiveUp{};
    switch (s.kind) {
      case StmtKind::Block: {
        pushScope();
        bool exits = false;
        for (const StmtPtr& b : s.body) exits = stmt(*b) || exits;
        scopes_.pop_back();
        return exits;
      }
      case StmtKind::Declaration:
        for (const VarDecl& d : s.decls) declare(d.name, d.init ? expr(*d.init) : Value{});
        return false;
      case StmtKind::Expression:
        if (s.expr) expr(*s.expr);
        return false;
      case StmtKind::If: return ifStmt(s);
      case StmtKind::For: {
        pushScope();
        if (s.init) stmt(*s.init);
        bool exits = loop(s);
        scopes_.pop_back();
        return exits;
      }
      case StmtKind::While:
      case StmtKind::DoWhile: return loop(s);
      case StmtKind::Break:
      case StmtKind::Continue: return true;
      case StmtKind::Return: {
        Value v = s.expr ? expr(*s.expr) : Value{};
        // A return that code beyond the thresholds never reaches gives
        // them nothing.
        if (v.dep == Dep::Raw && control_.dep == Dep::Flat && control_.beyond == false)
          v = flat(control_.thresholds, false);
        if (control_.dep != Dep::Free) v = combine(control_, v);
        result_ = result_ ? join(*result_, v) : v;
        return true;
      }
      case StmtKind::Empty: return false;
    }
    return false;
  }

  bool ifStmt(const Stmt& s) {
    Value c = expr(*s.expr);
    const Value saved = control_;
    const std::vector<Frame> before = scopes_;
    control_ = logical(TokenKind::AmpAmp, saved, c);
    bool exits = stmt(*s.then);
    Value thenControl = control_;
    std::vector<Frame> afterThen = scopes_;
    scopes_ = before;
    control_ = logical(TokenKind::AmpAmp, saved, negated(c));
    if (s.otherwise) exits = stmt(*s.otherwise) || exits;
    mergeInto(negated(c), afterThen);
    // After a branch that always returns, what follows runs only the other
    // way: `if (distance(p) < -k) return core;` leaves the rest of the
    // fablet unreachable beyond k.
    if (alwaysReturns(*s.then)) return true;  // control_: the else way's
    if (s.otherwise && alwaysReturns(*s.otherwise)) {
      control_ = thenControl;
      return true;
    }
    control_ = exits ? combine(thenControl, control_) : saved;
    return exits;
  }

  // Whether every way through `s` ends in a return (break and continue
  // leave less: a for loop's step still runs after a continue).
  static bool alwaysReturns(const Stmt& s) {
    switch (s.kind) {
      case StmtKind::Return: return true;
      case StmtKind::Block: return std::any_of(s.body.begin(), s.body.end(), [](const StmtPtr& b) { return alwaysReturns(*b); });
      case StmtKind::If: return s.otherwise && alwaysReturns(*s.then) && alwaysReturns(*s.otherwise);
      default: return false;
    }
  }

  bool loop(const Stmt& s) {
    constexpr int kMaxPasses = 16;
    const Value saved = control_;
    bool exits = false;
    Value end = saved;
    for (int pass = 0;; ++pass) {
      const std::vector<Frame> before = scopes_;
      Value c = s.expr ? expr(*s.expr) : Value{};
      control_ = combine(saved, c);
      if (stmt(*s.then)) exits = true;
      if (s.step) expr(*s.step);
      // How often the loop runs (and so whether it exhausts its budget)
      // depends on its condition and on what the body leaves early under.
      end = control_;
      loops_ = join(loops_, end);
      mergeInto(c, before);
      control_ = saved;
      if (converged(before)) break;
      if (pass == kMaxPasses) {
        for (std::size_t i = 0; i < scopes_.size(); ++i)
          for (auto& [name, v] : scopes_[i].vars)
            if (auto it = before[i].vars.find(name); it == before[i].vars.end() || !sameKind(it->second, v)) v = raw();
        break;
      }
    }
    if (exits) {
      // What follows a loop also runs when its body never did: a body's
      // return known not to be reached beyond the thresholds says nothing
      // of that.
      control_ = end;
      control_.beyond.reset();
    }
    return exits;
  }

  // Whether another pass of a loop would change nothing but versions.
  bool converged(const std::vector<Frame>& before) const {
    for (std::size_t i = 0; i < scopes_.size(); ++i)
      for (const auto& [name, v] : scopes_[i].vars)
        if (auto it = before[i].vars.find(name); it == before[i].vars.end() || !sameKind(it->second, v)) return false;
    return true;
  }

  static constexpr std::uint64_t kMaxSteps = 200000;
  const FabletDecl& fablet_;
  std::uint64_t steps_ = 0;
  std::uint64_t versions_ = 0;
  std::vector<Frame> scopes_;
  Value control_;
  std::optional<Value> result_;
  Value loops_;
  int depth_ = 0;
};

// The value of uniform `name` in the bound buffer, as reflection lays it out.
std::optional<double> uniformValue(const std::string& name, const json& reflection,
                                   std::span<const std::uint8_t> uniforms) {
  for (const json& u : reflection.at("uniforms")) {
    if (u.at("name") != name) continue;
    const std::size_t offset = u.at("offset");
    if (offset + 4 > uniforms.size()) return std::nullopt;
    std::uint32_t word;
    std::memcpy(&word, uniforms.data() + offset, 4);
    const std::string type = u.at("type");
    if (type == "float") return std::bit_cast<float>(word);
    if (type == "int") return std::bit_cast<std::int32_t>(word);
    if (type == "uint") return word;
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

json distanceBand(const FabletDecl& fablet) {
  if (!fablet.volume.present || !fablet.volume.uses.distance) return nullptr;
  Value v;
  try {
    v = Interpreter(fablet).volume();
  } catch (const GiveUp&) {
    return nullptr;
  }
  if (v.dep == Dep::Free) return {{"thresholds", json::array()}, {"steps", true}};
  if (v.dep != Dep::Flat) return nullptr;
  return {{"thresholds", v.thresholds}, {"steps", v.steps}};
}

std::optional<DistanceNeeds> evaluateDistanceBand(const json& reflection, std::span<const std::uint8_t> uniforms) {
  const json& band = reflection.value("distance_band", json());
  if (!band.is_object()) return std::nullopt;
  // The volume phase only sees voxels the object owns, inside, so d <= 0:
  // thresholds above 0 are never crossed.
  DistanceNeeds needs;
  double nearest = std::numeric_limits<double>::infinity();
  for (const json& t : band.at("thresholds")) {
    std::optional<double> x =
        band::evaluate(t, [&](const std::string& name) { return uniformValue(name, reflection, uniforms); });
    if (!x || !std::isfinite(*x)) return std::nullopt;
    needs.band = std::max(needs.band, -*x);
    if (*x <= 0) nearest = std::min(nearest, -*x);
  }
  if (band.value("steps", false)) needs.firstStep = std::isfinite(nearest) ? nearest : needs.band;
  return needs;
}

}  // namespace openfab::openfl
