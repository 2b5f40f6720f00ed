#include "core/openfl/interval_emitter.h"

#include "core/openfl/glsl_text.h"
#include "core/openfl/glsl_writer.h"
#include "core/openfl/interval_prelude.h"
#include "core/openfl/kernel_parts.h"

namespace openfab::openfl {
namespace {

// Thrown when a construct has no interval form; caught below.
struct Unsupported {
  std::string what;
  SourceRange at;
};

[[noreturn]] void unsupported(const SourceRange& at, const std::string& what) { throw Unsupported{what, at}; }

std::string intervalType(const Type& t, const SourceRange& at) {
  if (t.isBoolScalar()) return "IkB";
  if (t.isScalar() && t.is(ScalarKind::Int)) return "IkI1";
  if (t.is(ScalarKind::Float) && !t.isMatrix()) return "IkF" + std::to_string(t.rows());
  unsupported(at, "values of type " + t.name());
}

std::string emptyOf(const std::string& itype) { return itype == "IkB" ? "IkB(false, false)" : "ik_empty_" + itype + "()"; }

const char* builtinInterval(const std::string& name, std::size_t args) {
  struct Entry { const char* name; std::size_t args; };
  static constexpr Entry kSupported[] = {
      {"sqrt", 1}, {"abs", 1}, {"floor", 1}, {"ceil", 1}, {"exp", 1}, {"sin", 1}, {"cos", 1}, {"length", 1},
      {"min", 2}, {"max", 2}, {"dot", 2}, {"clamp", 3}, {"mix", 3},
  };
  for (const Entry& e : kSupported)
    if (name == e.name && args == e.args) return e.name;
  return nullptr;
}

class IntervalWriter {
 public:
  explicit IntervalWriter(GlslText& out) : out_(out) {}

  void function(const std::string& header, const Type& result, const Stmt& body, const SourceRange& at) {
    std::string r = intervalType(result, at);
    out_.mapToFablet(at.begin.line);
    out_.append(header + " {\n");
    // Locals of a call are fresh, so widening starts afresh in the callee.
    out_.append("  bool oflk_callerMaybe = oflk_maybe;\n  oflk_maybe = false;\n");
    out_.append("  " + r + " oflk_r = " + emptyOf(r) + ";\n  bool oflk_has = false;\n");
    returnType_ = r;
    for (const StmtPtr& s : body.body) statement(*s, 1);
    out_.append("  oflk_maybe = oflk_callerMaybe;\n  return oflk_r;\n}\n");
    out_.mapToGenerated();
  }

 private:
  void line(const SourceRange& at, int indent, const std::string& text) {
    out_.mapToFablet(at.begin.line);
    out_.append(std::string(static_cast<std::size_t>(indent) * 2, ' ') + text + "\n");
  }

  // `target = value`, widened when the assignment may not happen.
  std::string assign(const Expr& target, const std::string& value) {
    if (target.kind != ExprKind::Name) unsupported(target.range, "assignment to part of a value");
    std::string name = glslValueName(target.name);
    return "(" + name + " = oflk_maybe ? ik_hull(" + name + ", " + value + ") : " + value + ")";
  }

  std::string update(const Expr& e) {
    const Expr& target = *e.args[0];
    if (e.kind == ExprKind::IncDec) {
      std::string one = target.type.is(ScalarKind::Int) ? "ik_point(1)" : "ik_point(1.0)";
      return assign(target, std::string(e.op == TokenKind::PlusPlus ? "ik_add(" : "ik_sub(") + expr(target) + ", " + one + ")");
    }
    if (e.op == TokenKind::Assign) return assign(target, expr(*e.args[1]));
    static const std::pair<TokenKind, const char*> kCompound[] = {
        {TokenKind::PlusAssign, "ik_add"}, {TokenKind::MinusAssign, "ik_sub"},
        {TokenKind::StarAssign, "ik_mul"}, {TokenKind::SlashAssign, "ik_div"}};
    for (const auto& [op, fn] : kCompound)
      if (e.op == op) return assign(target, std::string(fn) + "(" + expr(target) + ", " + shaped(*e.args[1], target.type) + ")");
    unsupported(e.range, "operator " + describe(e.op));
  }

  // An operand broadcast to `shape` when it is a scalar and shape a vector.
  std::string shaped(const Expr& e, const Type& shape) {
    std::string v = expr(e);
    if (e.type.isScalar() && shape.isVector()) return "ik_splat" + std::to_string(shape.rows()) + "(" + v + ")";
    return v;
  }

  void statement(const Stmt& s, int indent) {
    std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    switch (s.kind) {
      case StmtKind::Block:
        line(s.range, indent, "{");
        for (const StmtPtr& c : s.body) statement(*c, indent + 1);
        out_.append(pad + "}\n");
        return;
      case StmtKind::Empty: return;
      case StmtKind::Declaration:
        for (const VarDecl& d : s.decls) {
          std::string t = intervalType(d.type, d.range);
          line(d.range, indent, t + " " + glslValueName(d.name) + " = " + (d.init ? expr(*d.init) : emptyOf(t)) + ";");
        }
        return;
      case StmtKind::Expression:
        if (s.expr->kind == ExprKind::Assign || s.expr->kind == ExprKind::IncDec) line(s.range, indent, update(*s.expr) + ";");
        else line(s.range, indent, expr(*s.expr) + ";");
        return;
      case StmtKind::If:
        line(s.range, indent, "{");
        line(s.range, indent + 1, "IkB oflk_c = " + expr(*s.expr) + ";");
        out_.append(pad + "  bool oflk_s = oflk_maybe;\n" + pad + "  if (!ik_certain(oflk_c)) oflk_maybe = true;\n");
        out_.append(pad + "  if (oflk_c.t) {\n");
        statement(*s.then, indent + 2);
        out_.append(pad + "  }\n");
        if (s.otherwise) {
          out_.append(pad + "  if (oflk_c.f) {\n");
          statement(*s.otherwise, indent + 2);
          out_.append(pad + "  }\n");
        }
        out_.append(pad + "  oflk_maybe = oflk_s;\n" + pad + "}\n");
        return;
      case StmtKind::For:
      case StmtKind::While:
      case StmtKind::DoWhile: loop(s, indent); return;
      case StmtKind::Break:
      case StmtKind::Continue:
        // Under an uncertain condition only some paths leave; no sound
        // bound follows, so the patch is reported unbounded.
        line(s.range, indent, std::string("if (oflk_maybe) oflk_unbounded = true; ") + (s.kind == StmtKind::Break ? "break;" : "continue;"));
        return;
      case StmtKind::Return:
        line(s.range, indent, "{");
        line(s.range, indent + 1, returnType_ + " oflk_v = " + expr(*s.expr) + ";");
        out_.append(pad + "  oflk_r = oflk_has ? ik_hull(oflk_r, oflk_v) : oflk_v;\n" + pad + "  oflk_has = true;\n");
        out_.append(pad + "  if (!oflk_maybe) { oflk_maybe = oflk_callerMaybe; return oflk_r; }\n" + pad + "}\n");
        return;
    }
  }

  void loop(const Stmt& s, int indent) {
    std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    line(s.range, indent, "{");
    if (s.init) statement(*s.init, indent + 1);
    bool doWhile = s.kind == StmtKind::DoWhile;
    std::string step = s.step ? (s.step->kind == ExprKind::Assign || s.step->kind == ExprKind::IncDec ? update(*s.step) : expr(*s.step)) : "";
    out_.append(pad + "  bool oflk_s = oflk_maybe;\n");
    if (doWhile) out_.append(pad + "  bool oflk_first = true;\n");
    out_.append(pad + "  for (;; " + (doWhile ? std::string("oflk_first = false") : step) + ") {\n");
    out_.append(pad + "    if (oflk_loopBudgetExceeded()) { oflk_unbounded = true; break; }\n");
    if (s.expr) {
      std::string test = "IkB oflk_c = " + expr(*s.expr) + "; if (!oflk_c.t) break; if (oflk_c.f) oflk_maybe = true;";
      line(s.expr->range, indent + 2, doWhile ? "if (!oflk_first) { " + test + " }" : test);
    }
    statement(*s.then, indent + 2);
    out_.append(pad + "  }\n" + pad + "  oflk_maybe = oflk_s;\n" + pad + "}\n");
  }

  std::string arguments(const Expr& e, std::size_t from) {
    std::string s;
    for (std::size_t i = from; i < e.args.size(); ++i) s += (i > from ? ", " : "") + expr(*e.args[i]);
    return s;
  }

  std::string expr(const Expr& e) {
    switch (e.kind) {
      case ExprKind::IntLiteral: return "ik_point(" + e.name + ")";
      case ExprKind::FloatLiteral: return "ik_point(" + glslFloatLiteral(e.name) + ")";
      case ExprKind::BoolLiteral: return "ik_bool(" + e.name + ")";
      case ExprKind::Name: {
        intervalType(e.type, e.range);
        std::string name = glslValueName(e.name);
        if (e.nameKind != NameKind::Uniform && e.nameKind != NameKind::Constant) return name;
        return e.type.isBoolScalar() ? "ik_bool(" + name + ")" : "ik_point(" + name + ")";
      }
      case ExprKind::Unary:
        if (e.op == TokenKind::Minus) return "ik_neg(" + expr(*e.args[0]) + ")";
        if (e.op == TokenKind::Plus) return expr(*e.args[0]);
        if (e.op == TokenKind::Bang) return "ik_not(" + expr(*e.args[0]) + ")";
        break;
      case ExprKind::Binary: return binary(e);
      case ExprKind::Ternary: return "ik_select(" + arguments(e, 0) + ")";
      case ExprKind::Call: return call(e);
      case ExprKind::MethodCall: {
        int n = e.type.components();
        std::string v = n == 1 ? "float" : "vec" + std::to_string(n);
        return "IkF" + std::to_string(n) + "(" + v + "(0.0), " + v + "(1.0))";  // unorm texels
      }
      case ExprKind::Member: return member(e);
      case ExprKind::Index: {
        const Expr& at = *e.args[1];
        bool constant = at.kind == ExprKind::IntLiteral || (at.kind == ExprKind::Name && at.nameKind == NameKind::Constant);
        if (!constant || !e.args[0]->type.isVector() || !e.type.is(ScalarKind::Float)) break;
        std::string base = expr(*e.args[0]);
        std::string i = at.kind == ExprKind::IntLiteral ? at.name : glslValueName(at.name);
        return "IkF1(" + base + ".lo[" + i + "], " + base + ".hi[" + i + "])";
      }
      case ExprKind::Conversion: return conversion(e);
      default: break;
    }
    unsupported(e.range, "this expression");
  }

  std::string binary(const Expr& e) {
    const Expr& a = *e.args[0];
    const Expr& b = *e.args[1];
    switch (e.op) {
      case TokenKind::AmpAmp: return "ik_and(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::PipePipe: return "ik_or(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::Less: return "ik_lt(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::LessEq: return "ik_le(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::Greater: return "ik_gt(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::GreaterEq: return "ik_ge(" + expr(a) + ", " + expr(b) + ")";
      case TokenKind::EqEq:
      case TokenKind::NotEq:
        if (!a.type.isScalar() || a.type.isBoolScalar()) break;
        return std::string(e.op == TokenKind::EqEq ? "ik_eq(" : "ik_ne(") + expr(a) + ", " + expr(b) + ")";
      case TokenKind::Plus:
      case TokenKind::Minus:
      case TokenKind::Star:
      case TokenKind::Slash: {
        if (a.type.isMatrix() || b.type.isMatrix()) break;
        if (e.op == TokenKind::Slash && !e.type.is(ScalarKind::Float)) break;
        static const char* const kFn[] = {"ik_add(", "ik_sub(", "ik_mul(", "ik_div("};
        int index = e.op == TokenKind::Plus ? 0 : e.op == TokenKind::Minus ? 1 : e.op == TokenKind::Star ? 2 : 3;
        return kFn[index] + shaped(a, e.type) + ", " + shaped(b, e.type) + ")";
      }
      default: break;
    }
    unsupported(e.range, "operator " + describe(e.op) + " on " + a.type.name());
  }

  std::string call(const Expr& e) {
    if (e.callKind == CallKind::Builtin) {
      const char* name = builtinInterval(e.builtinGlsl, e.args.size());
      if (!name || !e.type.is(ScalarKind::Float)) unsupported(e.range, e.name + "()");
      std::string s = std::string("ik_") + name + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + shaped(*e.args[i], e.args[0]->type);
      return s + ")";
    }
    if (e.callKind == CallKind::UserFunction) {
      for (const Param& p : e.function->params)
        if (p.direction != ParamDirection::In) unsupported(e.range, "'out' arguments");
      return "fi_" + e.name + "(" + arguments(e, 0) + ")";
    }
    if (e.callKind == CallKind::Constructor && e.type.is(ScalarKind::Float) && !e.type.isMatrix()) {
      if (e.args.size() == 1 && e.args[0]->type.isScalar()) {
        std::string v = e.args[0]->type.is(ScalarKind::Int) ? "ik_float(" + expr(*e.args[0]) + ")" : expr(*e.args[0]);
        return e.type.isScalar() ? v : "ik_splat" + std::to_string(e.type.rows()) + "(" + v + ")";
      }
      bool scalars = true;
      for (const ExprPtr& a : e.args) scalars = scalars && a->type.isScalar() && a->type.is(ScalarKind::Float);
      if (scalars && static_cast<int>(e.args.size()) == e.type.rows()) {
        std::string v = e.type.glslName(), lo = v + "(", hi = v + "(";
        for (std::size_t i = 0; i < e.args.size(); ++i) {
          std::string x = expr(*e.args[i]);
          lo += (i ? ", " : "") + x + ".lo";
          hi += (i ? ", " : "") + x + ".hi";
        }
        return "IkF" + std::to_string(e.type.rows()) + "(" + lo + "), " + hi + "))";
      }
    }
    unsupported(e.range, e.name + "()");
  }

  std::string member(const Expr& e) {
    const Expr& base = *e.args[0];
    if (e.memberKind == MemberKind::Attribute) return glslValueName(base.name) + "." + e.name;
    if (e.memberKind == MemberKind::Swizzle && base.type.is(ScalarKind::Float)) {
      std::string b = expr(base);
      return "IkF" + std::to_string(e.type.rows()) + "(" + b + ".lo." + e.name + ", " + b + ".hi." + e.name + ")";
    }
    unsupported(e.range, "member '" + e.name + "'");
  }

  std::string conversion(const Expr& e) {
    const Type& from = e.args[0]->type;
    const Type& to = e.type;
    std::string v = expr(*e.args[0]);
    if (from.isScalar() && from.is(ScalarKind::Int) && to.is(ScalarKind::Float)) v = "ik_float(" + v + ")";
    else if (!(from.scalarKind() == to.scalarKind())) unsupported(e.range, "conversion to " + to.name());
    if (from.isScalar() && to.isVector()) return "ik_splat" + std::to_string(to.rows()) + "(" + v + ")";
    if (from.rows() != to.rows()) unsupported(e.range, "conversion to " + to.name());
    return v;
  }

  GlslText& out_;
  std::string returnType_;
};

std::string helperHeader(const FunctionDecl& fn) {
  std::string s = intervalType(fn.returnType, fn.range) + " fi_" + fn.name + "(";
  for (std::size_t i = 0; i < fn.params.size(); ++i) {
    const Param& p = fn.params[i];
    if (p.direction != ParamDirection::In) unsupported(p.range, "'out' parameters");
    s += (i ? ", " : "") + intervalType(p.type, p.range) + " " + glslValueName(p.name);
  }
  return s + ")";
}

std::string emit(const FabletDecl& fablet, const KernelOptions& options) {
  const PhaseDecl& phase = fablet.surface;
  std::vector<abi::Binding> bindings = abi::moduleBindings(fablet, Phase::Surface, true);
  abi::RecordLayout in = abi::surfaceInputLayout(phase);
  GlslText text;
  commonHeader(text, fablet, options, KernelFlavor::IntervalSurface, bindings);
  text.append(intervalPrelude());
  text.append("bool oflk_maybe = false;\nbool oflk_unbounded = false;\n");
  text.append("struct OflkISurfaceAttributes { IkF3 position; IkF3 n; IkF2 uv; IkF3 dPdu; IkF3 dPdv; };\n");
  text.append(texelInput(bindings, abi::BindingRole::Items, "oflk_in") +
              storageBuffer(bindings, abi::BindingRole::Output, "writeonly", "OflkBounds", "float oflk_out[];"));
  GlslWriter constants(text);
  constants.items(fablet, {});
  IntervalWriter writer(text);
  std::set<const FunctionDecl*> helpers = reachableFunctions(phase);
  for (const ItemRef& item : fablet.order) {
    if (item.kind != ItemKind::Function || !helpers.count(fablet.functions[item.index].get())) continue;
    const FunctionDecl& fn = *fablet.functions[item.index];
    writer.function(helperHeader(fn), fn.returnType, *fn.body, fn.range);
  }
  std::string params;
  for (const Param& p : phase.varyings) {
    std::string t = p.type.isHandle(HandleKind::SurfaceAttributes) ? "OflkISurfaceAttributes" : intervalType(p.type, p.range);
    params += (params.empty() ? "" : ", ") + std::string(p.direction == ParamDirection::Out ? "inout " : "") + t + " " + glslValueName(p.name);
  }
  writer.function("IkF3 oflk_isurface(" + params + ")", Type::vector(ScalarKind::Float, 3), *phase.body, phase.range);

  // Patch records hold every input word twice: the lows, then the highs.
  std::string s = "void main() {\n  if (!ofl_dispatch_active()) return;\n  uint local = ofl_dispatch_local();\n";
  const std::uint32_t texels = in.stride / abi::kTexelWords;
  s += "  uint first = local * " + wordIndex(2 * texels) + ";\n";
  s += fetchRecord("oflk_in", "first", in.stride, "lo") + fetchRecord("oflk_in", "first + " + wordIndex(texels), in.stride, "hi");
  s += "  OflkISurfaceAttributes attr;\n";
  auto decode = [&](const abi::RecordField& f) {
    std::string t = intervalType(f.type, phase.range);
    if (t == "IkB") return "IkB(" + decodeField(f, "hi") + ", !" + decodeField(f, "lo") + ")";
    return t + "(" + decodeField(f, "lo") + ", " + decodeField(f, "hi") + ")";
  };
  for (std::size_t i = 0; i < abi::kSurfaceHeaderFields; ++i) s += "  attr." + in.fields[i].name + " = " + decode(in.fields[i]) + ";\n";
  std::string args = phaseArguments(
      phase, "attr",
      [](const Param& p) {
        std::string t = intervalType(p.type, p.range);
        return t + " v_" + p.name + " = " + emptyOf(t);
      },
      [&](const Param& p) {
        for (std::size_t i = abi::kSurfaceHeaderFields; i < in.fields.size(); ++i)
          if (in.fields[i].name == p.name) return decode(in.fields[i]);
        return std::string();
      },
      s);
  s += "  IkF3 d = oflk_isurface(" + args + ");\n";
  s += "  if (oflk_unbounded) d = ik_full_IkF3();\n";
  s += "  uint w = local * 6u;\n";
  s += "  oflk_out[w + 0u] = d.lo.x; oflk_out[w + 1u] = d.lo.y; oflk_out[w + 2u] = d.lo.z;\n";
  s += "  oflk_out[w + 3u] = d.hi.x; oflk_out[w + 4u] = d.hi.y; oflk_out[w + 5u] = d.hi.z;\n";
  s += "  oflk_reportStatus(ofl_dispatch_element());\n}\n";
  text.append(s);
  return text.text();
}

}  // namespace

IntervalKernel emitIntervalSurfaceKernel(const FabletDecl& fablet, const KernelOptions& options) {
  try {
    return {emit(fablet, options), ""};
  } catch (const Unsupported& u) {
    return {std::nullopt, u.what + " at " + std::to_string(u.at.begin.line) + ":" + std::to_string(u.at.begin.column)};
  }
}

}  // namespace openfab::openfl
