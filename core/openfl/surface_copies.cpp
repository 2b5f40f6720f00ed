#include "core/openfl/surface_copies.h"

namespace openfab::openfl {
namespace {

// By name, whatever it resolves to: a shadowing local counts too, which
// only ever keeps an output from being taken for a copy.
bool mentions(const Expr& e, const std::string& name) {
  if (e.kind == ExprKind::Name && e.name == name) return true;
  for (const ExprPtr& a : e.args)
    if (a && mentions(*a, name)) return true;
  return false;
}

bool mentions(const Stmt& s, const std::string& name) {
  auto in = [&](const ExprPtr& e) { return e && mentions(*e, name); };
  auto inStmt = [&](const StmtPtr& c) { return c && mentions(*c, name); };
  for (const StmtPtr& c : s.body)
    if (inStmt(c)) return true;
  for (const VarDecl& d : s.decls) {
    if (in(d.init)) return true;
    for (const ExprPtr& size : d.typeSyntax.arraySizes)
      if (in(size)) return true;
  }
  return in(s.expr) || in(s.step) || inStmt(s.init) || inStmt(s.then) || inStmt(s.otherwise);
}

bool mayReturn(const Stmt& s) {
  if (s.kind == StmtKind::Return) return true;
  for (const StmtPtr& c : s.body)
    if (mayReturn(*c)) return true;
  for (const Stmt* c : {s.init.get(), s.then.get(), s.otherwise.get()})
    if (c && mayReturn(*c)) return true;
  return false;
}

bool isVarying(const Expr& e) { return e.kind == ExprKind::Name && e.nameKind == NameKind::SurfaceVarying; }

}  // namespace

std::optional<std::string> copiedInput(const PhaseDecl& surface, const std::string& output) {
  if (!surface.present || !surface.body) return std::nullopt;
  const std::vector<StmtPtr>& statements = surface.body->body;
  for (std::size_t i = 0; i < statements.size(); ++i) {
    const Stmt& s = *statements[i];
    if (mayReturn(s)) return std::nullopt;
    if (!mentions(s, output)) continue;
    // The first statement that mentions the output must be the copy.
    const Expr* e = s.kind == StmtKind::Expression ? s.expr.get() : nullptr;
    if (!e || e->kind != ExprKind::Assign || e->op != TokenKind::Assign || !isVarying(*e->args[0]) ||
        e->args[0]->name != output || !isVarying(*e->args[1]) || e->args[0]->type != e->args[1]->type)
      return std::nullopt;
    const std::string& input = e->args[1]->name;
    const bool isInput = [&] {
      for (const Param& p : surface.varyings)
        if (p.name == input) return p.direction == ParamDirection::In;
      return false;
    }();
    if (!isInput) return std::nullopt;
    for (std::size_t before = 0; before < i; ++before)
      if (mentions(*statements[before], input)) return std::nullopt;
    for (std::size_t after = i + 1; after < statements.size(); ++after)
      if (mentions(*statements[after], output)) return std::nullopt;
    return input;
  }
  return std::nullopt;
}

}  // namespace openfab::openfl
