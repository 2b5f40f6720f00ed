#pragma once
// Recursive-descent parser from tokens to the syntax tree. Syntax errors
// are reported and the parser resynchronises at the next ';' or '}', so one
// compile lists several mistakes. Nesting is bounded, so hostile input
// cannot exhaust the stack.
#include <memory>
#include <vector>

#include "core/openfl/ast.h"
#include "core/openfl/diagnostics.h"

namespace openfab::openfl {

// Parses one file holding exactly one `fablet Name { ... }`. Returns null
// only when not even the fablet header could be read.
std::unique_ptr<FabletDecl> parseFablet(const std::vector<Token>& tokens, Diagnostics& diagnostics);

}  // namespace openfab::openfl
