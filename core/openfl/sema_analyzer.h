#pragma once
// The semantic analyzer's state, shared by its declaration, statement,
// expression and call checks (one .cpp each).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/openfl/ast.h"
#include "core/openfl/diagnostics.h"
#include "core/openfl/sema_scope.h"
#include "core/openfl/stdlib_catalog.h"

namespace openfab::openfl {

class Analyzer {
 public:
  Analyzer(FabletDecl& fablet, const StdlibCatalog& stdlib, Diagnostics& diagnostics)
      : fablet_(fablet), stdlib_(stdlib), diagnostics_(diagnostics) {}
  void run();

 private:
  // declarations (sema_declarations.cpp)
  Type resolveType(TypeSyntax& syntax);
  void declareUniforms();
  void declareConstant(VarDecl& decl, bool global);
  void declareStruct(StructDecl& decl);
  void analyzeFunction(FunctionDecl& fn);
  void analyzePhase(PhaseDecl& phase);
  void checkVaryings(PhaseDecl& phase);
  void checkHandleStorage(const Type& type, SourceRange where, const std::string& what, bool local);

  // statements (sema_statements.cpp)
  void statement(Stmt& s);
  void block(Stmt& s, bool newScope);
  void declaration(VarDecl& decl);
  void condition(ExprPtr& e, const char* what);

  // expressions (sema_expressions.cpp)
  void expr(ExprPtr& e);
  void coerce(ExprPtr& e, const Type& to, const std::string& context);
  void literal(Expr& e);
  void name(Expr& e);
  void unary(ExprPtr& e);
  void binary(ExprPtr& e);
  void assignment(ExprPtr& e);
  void incDec(Expr& e);
  void ternary(ExprPtr& e);
  void member(Expr& e);
  void index(Expr& e);
  bool requireAssignable(const Expr& target, SourceRange where);
  std::optional<long long> constantInt(const Expr& e) const;
  bool isConstantExpression(const Expr& e) const;

  // calls (sema_calls.cpp)
  void call(ExprPtr& e);
  void constructor(Expr& e, const Type& type);
  void userCall(Expr& e);
  void stdlibCall(Expr& e);
  void methodCall(Expr& e);
  void distanceCall(Expr& e);
  void notePhaseUse(bool distance, SourceRange where);
  void mergeUses(const FunctionDecl& callee, SourceRange where);

  void error(SourceRange range, std::string message) { diagnostics_.error(range, std::move(message)); }

  FabletDecl& fablet_;
  const StdlibCatalog& stdlib_;
  Diagnostics& diagnostics_;
  Scopes scopes_;
  std::map<std::string, std::vector<const FunctionDecl*>> functions_;
  std::map<std::string, const StructDecl*> structs_;

  // What is being analyzed right now.
  const FunctionDecl* function_ = nullptr;  // helper being analyzed, or null in a phase
  std::optional<Phase> phase_;              // phase being analyzed
  PhaseUse* uses_ = nullptr;                // where phase-restricted uses are recorded
  Type returnType_;
  int loopDepth_ = 0;
};

}  // namespace openfab::openfl
