#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/openfl/handle_members.h"
#include "core/openfl/sema_analyzer.h"

namespace openfab::openfl {
namespace {

bool isArithmetic(TokenKind op) {
  return op == TokenKind::Plus || op == TokenKind::Minus || op == TokenKind::Star || op == TokenKind::Slash;
}
bool isBitwise(TokenKind op) {
  return op == TokenKind::Percent || op == TokenKind::Amp || op == TokenKind::Pipe || op == TokenKind::Caret ||
         op == TokenKind::Shl || op == TokenKind::Shr;
}
bool isRelational(TokenKind op) {
  return op == TokenKind::Less || op == TokenKind::Greater || op == TokenKind::LessEq || op == TokenKind::GreaterEq;
}

// The binary operator a compound assignment applies (+= -> +).
TokenKind compoundOperator(TokenKind op) {
  switch (op) {
    case TokenKind::PlusAssign: return TokenKind::Plus;
    case TokenKind::MinusAssign: return TokenKind::Minus;
    case TokenKind::StarAssign: return TokenKind::Star;
    case TokenKind::SlashAssign: return TokenKind::Slash;
    case TokenKind::PercentAssign: return TokenKind::Percent;
    case TokenKind::AmpAssign: return TokenKind::Amp;
    case TokenKind::PipeAssign: return TokenKind::Pipe;
    case TokenKind::CaretAssign: return TokenKind::Caret;
    case TokenKind::ShlAssign: return TokenKind::Shl;
    case TokenKind::ShrAssign: return TokenKind::Shr;
    default: return TokenKind::End;
  }
}

ScalarKind widerKind(ScalarKind a, ScalarKind b) {
  if (a == ScalarKind::Float || b == ScalarKind::Float) return ScalarKind::Float;
  if (a == ScalarKind::Uint || b == ScalarKind::Uint) return ScalarKind::Uint;
  return ScalarKind::Int;
}

// Result shape of `a op b` for arithmetic on numbers of one scalar kind,
// following GLSL (component-wise, scalar broadcast, linear algebra for *).
std::optional<Type> arithmeticShape(const Type& a, const Type& b, TokenKind op) {
  if (a.rows() == b.rows() && a.cols() == b.cols()) return a;
  if (a.isScalar()) return b;
  if (b.isScalar()) return a;
  if (op != TokenKind::Star) return std::nullopt;
  if (a.isMatrix() && b.isVector() && a.cols() == b.rows()) return Type::vector(ScalarKind::Float, a.rows());
  if (a.isVector() && b.isMatrix() && a.rows() == b.rows()) return Type::vector(ScalarKind::Float, b.cols());
  return std::nullopt;
}

const Expr& rootOf(const Expr& e) {
  const Expr* at = &e;
  while ((at->kind == ExprKind::Member || at->kind == ExprKind::Index) && !at->args.empty()) at = at->args[0].get();
  return *at;
}

int swizzleIndex(char c) {
  static constexpr std::string_view kSets[] = {"xyzw", "rgba", "stpq"};
  for (std::string_view set : kSets) {
    std::size_t i = set.find(c);
    if (i != std::string_view::npos) return static_cast<int>(i);
  }
  return -1;
}

int swizzleSet(char c) {
  static constexpr std::string_view kSets[] = {"xyzw", "rgba", "stpq"};
  for (int s = 0; s < 3; ++s)
    if (kSets[s].find(c) != std::string_view::npos) return s;
  return -1;
}

}  // namespace

void Analyzer::coerce(ExprPtr& e, const Type& to, const std::string& context) {
  if (e->type.isError() || to.isError() || e->type == to) return;
  if (!implicitlyConvertible(e->type, to)) {
    error(e->range, "cannot convert " + e->type.name() + " to " + to.name() + " in " + context);
    return;
  }
  auto conversion = std::make_unique<Expr>();
  conversion->kind = ExprKind::Conversion;
  conversion->range = e->range;
  conversion->type = to;
  conversion->args.push_back(std::move(e));
  e = std::move(conversion);
}

void Analyzer::expr(ExprPtr& e) {
  switch (e->kind) {
    case ExprKind::IntLiteral:
    case ExprKind::UintLiteral:
    case ExprKind::FloatLiteral:
    case ExprKind::BoolLiteral: literal(*e); return;
    case ExprKind::Name: name(*e); return;
    case ExprKind::Unary: unary(e); return;
    case ExprKind::Binary: binary(e); return;
    case ExprKind::Assign: assignment(e); return;
    case ExprKind::IncDec: incDec(*e); return;
    case ExprKind::Ternary: ternary(e); return;
    case ExprKind::Call: call(e); return;
    case ExprKind::MethodCall: methodCall(*e); return;
    case ExprKind::Member: member(*e); return;
    case ExprKind::Index: index(*e); return;
    case ExprKind::Conversion: return;  // already analyzed
  }
}

void Analyzer::literal(Expr& e) {
  switch (e.kind) {
    case ExprKind::BoolLiteral: e.type = Type::scalar(ScalarKind::Bool); return;
    case ExprKind::FloatLiteral: {
      errno = 0;
      double value = std::strtod(e.name.c_str(), nullptr);
      if (errno == ERANGE || !std::isfinite(value) || std::fabs(value) > 3.4028234663852886e38)
        error(e.range, "float literal " + e.name + " is out of range");
      e.type = Type::scalar(ScalarKind::Float);
      return;
    }
    default: {
      errno = 0;
      unsigned long long value = std::strtoull(e.name.c_str(), nullptr, 0);
      if (errno == ERANGE || value > 0xFFFFFFFFull) error(e.range, "integer literal " + e.name + " does not fit in 32 bits");
      e.type = Type::scalar(e.kind == ExprKind::IntLiteral ? ScalarKind::Int : ScalarKind::Uint);
      return;
    }
  }
}

void Analyzer::name(Expr& e) {
  const Symbol* symbol = scopes_.lookup(e.name);
  if (!symbol) {
    if (functions_.count(e.name)) error(e.range, "'" + e.name + "' is a function; call it with ()");
    else error(e.range, "undefined name '" + e.name + "'");
    e.type = Type::error();
    return;
  }
  e.type = symbol->type;
  e.nameKind = symbol->kind;
  e.assignable = symbol->assignable;
  if (e.type.isHandle(HandleKind::MaterialComposition) && uses_ && !uses_->composition) {
    uses_->composition = true;
    uses_->firstComposition = e.range;
  }
}

void Analyzer::unary(ExprPtr& e) {
  expr(e->args[0]);
  const Type& t = e->args[0]->type;
  e->type = t;
  if (t.isError()) return;
  bool ok = false;
  switch (e->op) {
    case TokenKind::Minus:
    case TokenKind::Plus: ok = t.isNumeric() && !t.is(ScalarKind::Bool); break;
    case TokenKind::Bang: ok = t.isBoolScalar(); break;
    case TokenKind::Tilde: ok = t.is(ScalarKind::Int) || t.is(ScalarKind::Uint); break;
    default: break;
  }
  if (!ok) {
    error(e->range, "operator " + describe(e->op) + " cannot be applied to " + t.name());
    e->type = Type::error();
  }
}

void Analyzer::binary(ExprPtr& e) {
  expr(e->args[0]);
  expr(e->args[1]);
  const Type a = e->args[0]->type;
  const Type b = e->args[1]->type;
  e->type = Type::error();
  if (a.isError() || b.isError()) return;
  TokenKind op = e->op;
  auto fail = [&] {
    error(e->range, "operator " + describe(op) + " cannot be applied to " + a.name() + " and " + b.name());
  };
  if (op == TokenKind::AmpAmp || op == TokenKind::PipePipe) {
    if (!a.isBoolScalar() || !b.isBoolScalar()) return fail();
    e->type = a;
    return;
  }
  if (op == TokenKind::EqEq || op == TokenKind::NotEq) {
    bool materials = a.isHandle(HandleKind::Material) && b.isHandle(HandleKind::Material);
    if (materials) {
      e->type = Type::scalar(ScalarKind::Bool);
      return;
    }
    if (a.containsHandle() || b.containsHandle()) return fail();
    if (a.isNumeric() && b.isNumeric() && !(a.is(ScalarKind::Bool) || b.is(ScalarKind::Bool))) {
      ScalarKind k = widerKind(a.scalarKind(), b.scalarKind());
      if (a.rows() != b.rows() || a.cols() != b.cols()) return fail();
      coerce(e->args[0], a.withScalar(k), "the comparison");
      coerce(e->args[1], b.withScalar(k), "the comparison");
    } else if (!(a == b)) {
      return fail();
    }
    e->type = Type::scalar(ScalarKind::Bool);
    return;
  }
  if (!a.isNumeric() || !b.isNumeric() || a.is(ScalarKind::Bool) || b.is(ScalarKind::Bool)) return fail();
  ScalarKind k = widerKind(a.scalarKind(), b.scalarKind());
  if (isRelational(op)) {
    if (!a.isScalar() || !b.isScalar()) {
      error(e->range, "operator " + describe(op) + " compares scalars; use lessThan() etc. for vectors, found " +
                          a.name() + " and " + b.name());
      return;
    }
    coerce(e->args[0], a.withScalar(k), "the comparison");
    coerce(e->args[1], b.withScalar(k), "the comparison");
    e->type = Type::scalar(ScalarKind::Bool);
    return;
  }
  if (isBitwise(op) && k == ScalarKind::Float) return fail();
  if (isBitwise(op) && (a.isMatrix() || b.isMatrix())) return fail();
  if (!isArithmetic(op) && !isBitwise(op)) return fail();
  std::optional<Type> shape = arithmeticShape(a, b, op);
  if (!shape) return fail();
  // Operands keep their own shape (GLSL broadcasts scalars) but share
  // the wider scalar kind, made explicit so the GLSL is unambiguous.
  coerce(e->args[0], a.withScalar(k), "the operation");
  coerce(e->args[1], b.withScalar(k), "the operation");
  e->type = shape->withScalar(k);
}

bool Analyzer::requireAssignable(const Expr& target, SourceRange where) {
  if (target.type.isError() || target.assignable) return true;
  const Expr& root = rootOf(target);
  if (root.kind == ExprKind::Name && root.nameKind == NameKind::Uniform)
    error(where, "cannot assign to uniform '" + root.name + "'; uniforms are read-only inside a fablet");
  else if (root.kind == ExprKind::Name && root.nameKind == NameKind::Constant)
    error(where, "cannot assign to constant '" + root.name + "'");
  else
    error(where, "the left side is not assignable");
  return false;
}

void Analyzer::assignment(ExprPtr& e) {
  expr(e->args[0]);
  expr(e->args[1]);
  Expr& target = *e->args[0];
  e->type = target.type;
  if (!requireAssignable(target, e->range)) return;
  if (target.type.isHandle(HandleKind::ImageTexture2D) || target.type.isHandle(HandleKind::ImageTexture3D)) {
    error(e->range, "textures cannot be assigned");
    return;
  }
  if (e->op == TokenKind::Assign) {
    coerce(e->args[1], target.type, "the assignment to " + target.type.name());
    return;
  }
  // x op= y must mean x = x op y with x's type unchanged.
  auto probe = std::make_unique<Expr>();
  probe->kind = ExprKind::Binary;
  probe->op = compoundOperator(e->op);
  probe->range = e->range;
  auto lhsCopy = std::make_unique<Expr>();
  lhsCopy->kind = ExprKind::Conversion;  // stands for the already analyzed target
  lhsCopy->type = target.type;
  lhsCopy->range = target.range;
  probe->args.push_back(std::move(lhsCopy));
  probe->args.push_back(std::move(e->args[1]));
  std::size_t before = diagnostics_.errors().size();
  binary(probe);
  e->args[1] = std::move(probe->args[1]);
  if (diagnostics_.errors().size() == before && !probe->type.isError() && !(probe->type == target.type))
    error(e->range, "the result " + probe->type.name() + " of " + describe(e->op) + " cannot be stored in " + target.type.name());
}

void Analyzer::incDec(Expr& e) {
  expr(e.args[0]);
  const Expr& target = *e.args[0];
  e.type = target.type;
  if (target.type.isError()) return;
  if (!target.type.isNumeric() || target.type.is(ScalarKind::Bool)) {
    error(e.range, "operator " + describe(e.op) + " cannot be applied to " + target.type.name());
    return;
  }
  requireAssignable(target, e.range);
}

void Analyzer::ternary(ExprPtr& e) {
  condition(e->args[0], "the condition of ?:");
  expr(e->args[1]);
  expr(e->args[2]);
  const Type a = e->args[1]->type;
  const Type b = e->args[2]->type;
  if (implicitlyConvertible(b, a) && !(a.isScalar() && !b.isScalar())) {
    coerce(e->args[2], a, "the conditional expression");
    e->type = a;
  } else if (implicitlyConvertible(a, b)) {
    coerce(e->args[1], b, "the conditional expression");
    e->type = b;
  } else {
    error(e->range, "the branches of ?: have different types, " + a.name() + " and " + b.name());
    e->type = Type::error();
  }
}

void Analyzer::member(Expr& e) {
  expr(e.args[0]);
  const Expr& base = *e.args[0];
  e.type = Type::error();
  if (base.type.isError()) return;
  if (base.type.isVector() || base.type.isScalar()) {
    bool repeats = false;
    int set = swizzleSet(e.name[0]);
    for (std::size_t i = 0; i < e.name.size(); ++i) {
      int c = swizzleIndex(e.name[i]);
      if (c < 0 || c >= base.type.rows() || swizzleSet(e.name[i]) != set || e.name.size() > 4) {
        error(e.range, "'" + e.name + "' is not a swizzle of " + base.type.name());
        return;
      }
      repeats = repeats || e.name.find(e.name[i], i + 1) != std::string::npos;
    }
    e.memberKind = MemberKind::Swizzle;
    e.type = Type::vector(base.type.scalarKind(), static_cast<int>(e.name.size()));
    e.assignable = base.assignable && !repeats;
    return;
  }
  if (base.type.isStruct()) {
    if (const StructField* f = base.type.structType()->field(e.name)) {
      e.memberKind = MemberKind::Field;
      e.type = f->type;
      e.assignable = base.assignable;
      return;
    }
    error(e.range, "struct " + base.type.name() + " has no field '" + e.name + "'");
    return;
  }
  if (base.type.isHandle()) {
    if (const HandleAttribute* a = handleAttribute(base.type.handleKind(), e.name)) {
      e.memberKind = MemberKind::Attribute;
      e.type = a->type;
      e.assignable = base.assignable;
      return;
    }
    std::string list;
    for (const HandleAttribute& a : handleAttributes(base.type.handleKind())) list += (list.empty() ? "" : ", ") + std::string(a.name);
    error(e.range, base.type.name() + " has no attribute '" + e.name + "'" + (list.empty() ? "" : " (it has " + list + ")"));
    return;
  }
  error(e.range, base.type.name() + " has no member '" + e.name + "'");
}

void Analyzer::index(Expr& e) {
  expr(e.args[0]);
  expr(e.args[1]);
  const Type& base = e.args[0]->type;
  const Type& at = e.args[1]->type;
  e.type = Type::error();
  if (base.isError() || at.isError()) return;
  if (!at.isScalar() || !(at.is(ScalarKind::Int) || at.is(ScalarKind::Uint))) {
    error(e.args[1]->range, "an index must be an int or uint, found " + at.name());
    return;
  }
  int size = 0;
  if (base.isArray()) {
    e.type = base.element();
    size = base.arraySize();
  } else if (base.isVector() || base.isMatrix()) {
    e.type = base.componentType();
    size = base.isMatrix() ? base.cols() : base.rows();
  } else {
    error(e.range, base.name() + " cannot be indexed");
    return;
  }
  if (std::optional<long long> i = constantInt(*e.args[1]); i && (*i < 0 || *i >= size))
    error(e.args[1]->range, "index " + std::to_string(*i) + " is out of range for " + base.name());
  e.assignable = e.args[0]->assignable;
}

std::optional<long long> Analyzer::constantInt(const Expr& e) const {
  switch (e.kind) {
    case ExprKind::IntLiteral:
    case ExprKind::UintLiteral: return static_cast<long long>(std::strtoull(e.name.c_str(), nullptr, 0) & 0xFFFFFFFFull);
    case ExprKind::Name: {
      const Symbol* s = scopes_.lookup(e.name);
      if (!s || !s->constant || !s->constant->init || !s->type.isScalar()) return std::nullopt;
      if (!s->type.is(ScalarKind::Int) && !s->type.is(ScalarKind::Uint)) return std::nullopt;
      return constantInt(*s->constant->init);
    }
    case ExprKind::Conversion:
      if (!e.type.is(ScalarKind::Int) && !e.type.is(ScalarKind::Uint)) return std::nullopt;
      return constantInt(*e.args[0]);
    case ExprKind::Unary:
      if (e.op == TokenKind::Minus) {
        if (auto v = constantInt(*e.args[0])) return -*v;
      }
      return std::nullopt;
    case ExprKind::Binary: {
      auto a = constantInt(*e.args[0]);
      auto b = constantInt(*e.args[1]);
      if (!a || !b || std::llabs(*a) > (1 << 30) || std::llabs(*b) > (1 << 30)) return std::nullopt;
      switch (e.op) {
        case TokenKind::Plus: return *a + *b;
        case TokenKind::Minus: return *a - *b;
        case TokenKind::Star: return *a * *b;
        case TokenKind::Slash: return *b == 0 ? std::nullopt : std::optional(*a / *b);
        default: return std::nullopt;
      }
    }
    default: return std::nullopt;
  }
}

bool Analyzer::isConstantExpression(const Expr& e) const {
  switch (e.kind) {
    case ExprKind::IntLiteral:
    case ExprKind::UintLiteral:
    case ExprKind::FloatLiteral:
    case ExprKind::BoolLiteral: return true;
    case ExprKind::Name: return e.nameKind == NameKind::Constant;
    case ExprKind::Assign:
    case ExprKind::IncDec:
    case ExprKind::MethodCall: return false;
    case ExprKind::Call:
      if (e.callKind != CallKind::Constructor && e.callKind != CallKind::Builtin) return false;
      break;
    default: break;
  }
  for (const ExprPtr& a : e.args)
    if (!isConstantExpression(*a)) return false;
  return true;
}

}  // namespace openfab::openfl
