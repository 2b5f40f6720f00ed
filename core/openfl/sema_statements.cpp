#include "core/openfl/sema_analyzer.h"

namespace openfab::openfl {

void Analyzer::block(Stmt& s, bool newScope) {
  if (newScope) scopes_.push();
  for (StmtPtr& child : s.body) statement(*child);
  if (newScope) scopes_.pop();
}

void Analyzer::condition(ExprPtr& e, const char* what) {
  expr(e);
  if (!e->type.isError() && !e->type.isBoolScalar())
    error(e->range, std::string(what) + " must be a bool, found " + e->type.name());
}

void Analyzer::statement(Stmt& s) {
  switch (s.kind) {
    case StmtKind::Block: block(s, true); return;
    case StmtKind::Empty: return;
    case StmtKind::Declaration:
      for (VarDecl& d : s.decls) declaration(d);
      return;
    case StmtKind::Expression: expr(s.expr); return;
    case StmtKind::If:
      condition(s.expr, "the if condition");
      scopes_.push();
      statement(*s.then);
      scopes_.pop();
      if (s.otherwise) {
        scopes_.push();
        statement(*s.otherwise);
        scopes_.pop();
      }
      return;
    case StmtKind::For:
      scopes_.push();
      if (s.init) statement(*s.init);
      if (s.expr) condition(s.expr, "the for condition");
      if (s.step) expr(s.step);
      ++loopDepth_;
      statement(*s.then);
      --loopDepth_;
      scopes_.pop();
      return;
    case StmtKind::While:
    case StmtKind::DoWhile:
      condition(s.expr, s.kind == StmtKind::While ? "the while condition" : "the do-while condition");
      ++loopDepth_;
      scopes_.push();
      statement(*s.then);
      scopes_.pop();
      --loopDepth_;
      return;
    case StmtKind::Break:
    case StmtKind::Continue:
      if (loopDepth_ == 0) error(s.range, std::string(s.kind == StmtKind::Break ? "'break'" : "'continue'") + " outside of a loop");
      return;
    case StmtKind::Return: {
      std::string where = function_ ? "function '" + function_->name + "'"
                          : phase_ == Phase::Surface ? std::string("@Surface") : std::string("@Volume");
      if (!s.expr) {
        if (!returnType_.isVoid() && !returnType_.isError())
          error(s.range, where + " must return a " + returnType_.name());
        return;
      }
      expr(s.expr);
      if (returnType_.isVoid()) {
        error(s.expr->range, where + " returns void and cannot return a value");
        return;
      }
      coerce(s.expr, returnType_, "the return value of " + where);
      return;
    }
  }
}

void Analyzer::declaration(VarDecl& d) {
  d.type = resolveType(d.typeSyntax);
  if (d.type.isVoid()) {
    error(d.range, "variable '" + d.name + "' cannot be void");
    d.type = Type::error();
  }
  checkHandleStorage(d.type, d.range, "'" + d.name + "'", true);
  if (d.type.isHandle(HandleKind::MaterialComposition)) {
    if (phase_ == Phase::Surface) error(d.range, "MaterialComposition is only available in @Volume; the surface phase outputs no materials");
    if (uses_ && !uses_->composition) {
      uses_->composition = true;
      uses_->firstComposition = d.range;
    }
  }
  if (d.init) {
    expr(d.init);
    coerce(d.init, d.type, "the initializer of '" + d.name + "'");
    if (d.isConst && !isConstantExpression(*d.init))
      error(d.init->range, "constant '" + d.name + "' must be initialized with a constant expression");
  }
  Symbol symbol{d.isConst ? NameKind::Constant : NameKind::Local, d.type, !d.isConst, d.range, d.isConst ? &d : nullptr};
  if (!scopes_.declare(d.name, symbol)) error(d.range, "'" + d.name + "' is already declared in this scope");
}

}  // namespace openfab::openfl
