#pragma once
// A compiler message as the editor shows it: underlined at its place in the
// text and listed in the problems list.
#include <QString>

namespace openfab::ui {

struct EditorDiagnostic {
  int line = 1;    // 1-based
  int column = 1;  // 1-based
  int length = 1;  // characters to underline
  QString message;
};

}  // namespace openfab::ui
