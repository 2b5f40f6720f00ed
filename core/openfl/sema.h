#pragma once
// Semantic analysis: resolves every name and type, checks the phase rules
// (what @Surface and @Volume may use), and annotates the tree for the code
// generators. All problems go to `diagnostics`; the tree is only handed to
// code generation when there were none.
#include "core/openfl/ast.h"
#include "core/openfl/diagnostics.h"
#include "core/openfl/stdlib_catalog.h"

namespace openfab::openfl {

// `stdlib` lists the standard library functions fablets may call.
void analyze(FabletDecl& fablet, const StdlibCatalog& stdlib, Diagnostics& diagnostics);

}  // namespace openfab::openfl
