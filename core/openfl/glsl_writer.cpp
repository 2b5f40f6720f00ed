#include "core/openfl/glsl_writer.h"

#include <functional>

namespace openfab::openfl {
namespace {

std::string indentation(int indent) { return std::string(static_cast<std::size_t>(indent) * 2, ' '); }

std::string op(TokenKind k) {
  std::string s = describe(k);
  return s.size() >= 2 && s.front() == '\'' ? s.substr(1, s.size() - 2) : s;
}

std::string directionKeyword(ParamDirection d) {
  switch (d) {
    case ParamDirection::In: return "in ";
    case ParamDirection::Out: return "out ";
    case ParamDirection::Inout: return "inout ";
  }
  return "";
}

void collectCalls(const Expr& e, std::vector<const FunctionDecl*>& found) {
  if (e.function) found.push_back(e.function);
  for (const ExprPtr& a : e.args) collectCalls(*a, found);
}

void collectCalls(const Stmt& s, std::vector<const FunctionDecl*>& found) {
  for (const StmtPtr& c : s.body) collectCalls(*c, found);
  for (const VarDecl& d : s.decls)
    if (d.init) collectCalls(*d.init, found);
  if (s.expr) collectCalls(*s.expr, found);
  if (s.step) collectCalls(*s.step, found);
  for (const Stmt* child : {s.init.get(), s.then.get(), s.otherwise.get()})
    if (child) collectCalls(*child, found);
}

}  // namespace

std::string glslFloatLiteral(const std::string& spelling) {
  bool hasPointOrExponent = spelling.find_first_of(".eE") != std::string::npos;
  return hasPointOrExponent ? spelling : spelling + ".0";
}

std::string glslValueName(const std::string& n) { return "u_" + n; }
std::string glslFunctionName(const std::string& n) { return "f_" + n; }
std::string glslFieldName(const std::string& n) { return "m_" + n; }

std::string glslType(const Type& type) {
  if (type.isArray()) return glslType(type.element());
  if (type.isHandle()) {
    switch (type.handleKind()) {
      case HandleKind::ImageTexture2D: return "OflTexture2D";
      case HandleKind::ImageTexture3D: return "OflTexture3D";
      case HandleKind::Material: return "uint";
      case HandleKind::MaterialComposition: return "OflkComposition";
      case HandleKind::SurfaceAttributes: return "OflkSurfaceAttributes";
      case HandleKind::VolumeAttributes: return "OflkVolumeAttributes";
    }
  }
  return type.glslName();
}

std::string glslDeclarator(const Type& type, const std::string& name) {
  std::string s = " " + name;
  for (const Type* t = &type; t->isArray(); t = &t->element()) s += "[" + std::to_string(t->arraySize()) + "]";
  return s;
}

std::set<const FunctionDecl*> reachableFunctions(const PhaseDecl& phase) {
  std::set<const FunctionDecl*> reached;
  std::vector<const FunctionDecl*> pending;
  collectCalls(*phase.body, pending);
  while (!pending.empty()) {
    const FunctionDecl* fn = pending.back();
    pending.pop_back();
    if (reached.insert(fn).second) collectCalls(*fn->body, pending);
  }
  return reached;
}

void GlslWriter::items(const FabletDecl& fablet, const std::set<const FunctionDecl*>& functions) {
  for (const ItemRef& item : fablet.order) {
    switch (item.kind) {
      case ItemKind::Struct: {
        const StructDecl& s = *fablet.structs[item.index];
        line(s.range, 0, "struct " + glslType(Type::structure(s.type.get())) + " {");
        for (const VarDecl& f : s.fields) line(f.range, 1, glslType(f.type) + glslDeclarator(f.type, glslFieldName(f.name)) + ";");
        out_.append("};\n");
        break;
      }
      case ItemKind::Constant: {
        const VarDecl& c = fablet.constants[item.index];
        line(c.range, 0, declaration(c) + ";");
        break;
      }
      case ItemKind::Function:
        if (functions.count(fablet.functions[item.index].get())) function(*fablet.functions[item.index]);
        break;
    }
  }
  out_.mapToGenerated();
}

void GlslWriter::function(const FunctionDecl& fn) {
  std::string header = glslType(fn.returnType) + " " + glslFunctionName(fn.name) + "(";
  for (std::size_t i = 0; i < fn.params.size(); ++i) {
    const Param& p = fn.params[i];
    header += (i ? ", " : "") + directionKeyword(p.direction) + glslType(p.type) + glslDeclarator(p.type, glslValueName(p.name));
  }
  line(fn.range, 0, header + ") {");
  body(*fn.body, 1);
  out_.append("}\n");
}

void GlslWriter::phaseFunction(const PhaseDecl& phase, const std::string& signature) {
  line(phase.range, 0, signature + " {");
  body(*phase.body, 1);
  out_.append("}\n");
  out_.mapToGenerated();
}

void GlslWriter::line(const SourceRange& at, int indent, const std::string& text) {
  out_.mapToFablet(at.begin.line);
  out_.append(indentation(indent) + text + "\n");
}

void GlslWriter::body(const Stmt& s, int indent) {
  for (const StmtPtr& child : s.body) statement(*child, indent);
}

std::string GlslWriter::declaration(const VarDecl& d) const {
  std::string s = (d.isConst ? "const " : "") + glslType(d.type) + glslDeclarator(d.type, glslValueName(d.name));
  if (d.init) s += " = " + expression(*d.init);
  else if (d.type.isHandle(HandleKind::MaterialComposition)) s += " = oflk_compositionEmpty()";  // a new composition is empty
  return s;
}

// Every loop iteration first spends one unit of the invocation's loop
// budget; when it runs out the loop breaks and the kernel reports the
// overflow, so a runaway fablet ends instead of hanging the device.
static const char* const kLoopGuard = "if (oflk_loopBudgetExceeded()) break;";

void GlslWriter::statement(const Stmt& s, int indent) {
  switch (s.kind) {
    case StmtKind::Block:
      line(s.range, indent, "{");
      body(s, indent + 1);
      out_.append(indentation(indent) + "}\n");
      return;
    case StmtKind::Empty: return;
    case StmtKind::Declaration:
      for (const VarDecl& d : s.decls) line(d.range, indent, declaration(d) + ";");
      return;
    case StmtKind::Expression: line(s.range, indent, expression(*s.expr) + ";"); return;
    case StmtKind::If:
      line(s.range, indent, "if (" + expression(*s.expr) + ") {");
      statement(*s.then, indent + 1);
      if (s.otherwise) {
        out_.append(indentation(indent) + "} else {\n");
        statement(*s.otherwise, indent + 1);
      }
      out_.append(indentation(indent) + "}\n");
      return;
    case StmtKind::For: {
      // The init runs in its own scope, as in OpenFL.
      line(s.range, indent, "{");
      if (s.init) statement(*s.init, indent + 1);
      std::string cond = s.expr ? expression(*s.expr) : "";
      std::string step = s.step ? expression(*s.step) : "";
      line(s.range, indent + 1, "for (; " + cond + "; " + step + ") {");
      out_.append(indentation(indent + 2) + kLoopGuard + "\n");
      statement(*s.then, indent + 2);
      out_.append(indentation(indent + 1) + "}\n" + indentation(indent) + "}\n");
      return;
    }
    case StmtKind::While:
      line(s.range, indent, "while (" + expression(*s.expr) + ") {");
      out_.append(indentation(indent + 1) + kLoopGuard + "\n");
      statement(*s.then, indent + 1);
      out_.append(indentation(indent) + "}\n");
      return;
    case StmtKind::DoWhile:
      line(s.range, indent, "do {");
      out_.append(indentation(indent + 1) + kLoopGuard + "\n");
      statement(*s.then, indent + 1);
      line(s.expr->range, indent, "} while (" + expression(*s.expr) + ");");
      return;
    case StmtKind::Break: line(s.range, indent, "break;"); return;
    case StmtKind::Continue: line(s.range, indent, "continue;"); return;
    case StmtKind::Return: line(s.range, indent, s.expr ? "return " + expression(*s.expr) + ";" : "return;"); return;
  }
}

std::string GlslWriter::arguments(const Expr& e, std::size_t from) const {
  std::string s;
  for (std::size_t i = from; i < e.args.size(); ++i) s += (i > from ? ", " : "") + expression(*e.args[i]);
  return s;
}

std::string GlslWriter::expression(const Expr& e) const {
  switch (e.kind) {
    case ExprKind::IntLiteral: return e.name;
    case ExprKind::UintLiteral: return e.name + "u";
    case ExprKind::FloatLiteral: return glslFloatLiteral(e.name);
    case ExprKind::BoolLiteral: return e.name;
    case ExprKind::Name: return glslValueName(e.name);
    case ExprKind::Unary: return "(" + op(e.op) + expression(*e.args[0]) + ")";
    case ExprKind::Binary: return "(" + expression(*e.args[0]) + " " + op(e.op) + " " + expression(*e.args[1]) + ")";
    case ExprKind::Assign: return "(" + expression(*e.args[0]) + " " + op(e.op) + " " + expression(*e.args[1]) + ")";
    case ExprKind::IncDec:
      return e.postfix ? "(" + expression(*e.args[0]) + op(e.op) + ")" : "(" + op(e.op) + expression(*e.args[0]) + ")";
    case ExprKind::Ternary:
      return "(" + expression(*e.args[0]) + " ? " + expression(*e.args[1]) + " : " + expression(*e.args[2]) + ")";
    case ExprKind::Call: return call(e);
    case ExprKind::MethodCall: return methodCall(e);
    case ExprKind::Member:
      if (e.memberKind == MemberKind::Field) return expression(*e.args[0]) + "." + glslFieldName(e.name);
      return expression(*e.args[0]) + "." + e.name;
    case ExprKind::Index: return expression(*e.args[0]) + "[" + expression(*e.args[1]) + "]";
    case ExprKind::Conversion: return glslType(e.type) + "(" + expression(*e.args[0]) + ")";
  }
  return "";
}

std::string GlslWriter::call(const Expr& e) const {
  switch (e.callKind) {
    case CallKind::Constructor: return glslType(e.type) + "(" + arguments(e, 0) + ")";
    case CallKind::UserFunction: return glslFunctionName(e.name) + "(" + arguments(e, 0) + ")";
    case CallKind::Distance: return "oflk_distance(" + arguments(e, 0) + ")";
    default: return e.builtinGlsl + "(" + arguments(e, 0) + ")";
  }
}

std::string GlslWriter::methodCall(const Expr& e) const {
  const Type& receiver = e.args[0]->type;
  if (receiver.isHandle(HandleKind::ImageTexture2D) || receiver.isHandle(HandleKind::ImageTexture3D)) {
    bool is3D = receiver.isHandle(HandleKind::ImageTexture3D);
    std::size_t coords = is3D ? 3 : 2;
    std::string coord = std::string(is3D ? "vec3(" : "vec2(");
    for (std::size_t i = 1; i <= coords; ++i) coord += (i > 1 ? ", " : "") + expression(*e.args[i]);
    coord += ")";
    std::string level = e.args.size() > coords + 1 ? expression(*e.args[coords + 1]) : "0.0";
    static const char* const kChannels[] = {".r", ".rg", ".rgb", ""};
    return e.builtinGlsl + "(" + expression(*e.args[0]) + ", " + coord + ", " + level + ")" + kChannels[e.type.components() - 1];
  }
  return e.builtinGlsl + "(" + arguments(e, 0) + ")";
}

}  // namespace openfab::openfl
