#pragma once
// Nested lexical scopes of names for semantic analysis.
#include <string>
#include <unordered_map>
#include <vector>

#include "core/openfl/ast.h"

namespace openfab::openfl {

struct Symbol {
  NameKind kind = NameKind::Unresolved;
  Type type;
  bool assignable = false;
  SourceRange declared;
  const VarDecl* constant = nullptr;  // constants: for constant folding
};

class Scopes {
 public:
  void push() { frames_.emplace_back(); }
  void pop() { frames_.pop_back(); }
  // False when the innermost scope already holds `name`.
  bool declare(const std::string& name, Symbol symbol) {
    return frames_.back().emplace(name, std::move(symbol)).second;
  }
  const Symbol* lookup(const std::string& name) const {
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
      auto found = it->find(name);
      if (found != it->end()) return &found->second;
    }
    return nullptr;
  }

 private:
  std::vector<std::unordered_map<std::string, Symbol>> frames_;
};

}  // namespace openfab::openfl
