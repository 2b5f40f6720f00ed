#pragma once
// Splits OpenFL source into tokens. Comments (// and /* */) and
// preprocessor-looking lines are not part of OpenFL: '#' is an error.
#include <vector>

#include "core/openfl/diagnostics.h"
#include "core/openfl/token.h"

namespace openfab::openfl {

// Returns every token followed by one End token. Bad characters and
// unterminated comments are reported and skipped, never fatal.
std::vector<Token> tokenize(const SourceFile& source, Diagnostics& diagnostics);

}  // namespace openfab::openfl
