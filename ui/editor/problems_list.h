#pragma once
// The problems list under the fablet editor: one row per diagnostic,
// "line:column  message"; activating a row (double click, Enter) asks the
// editor to jump there. Below the compiler's rows it shows what went wrong
// when the last good build ran (binding its uniforms, a runaway loop): such
// a problem has no place in the text, so its row jumps nowhere.
#include <vector>

#include <QListWidget>

#include "ui/editor/editor_diagnostic.h"

namespace openfab::ui {

class ProblemsList : public QListWidget {
  Q_OBJECT

 public:
  explicit ProblemsList(QWidget* parent = nullptr);
  void setDiagnostics(const std::vector<EditorDiagnostic>& diagnostics);
  // Empty clears it. Kept across compiles: it belongs to the build in use,
  // which a failed compile does not replace.
  void setRuntimeProblem(const QString& message);
  QString runtimeProblem() const { return runtimeProblem_; }

 Q_SIGNALS:
  void problemActivated(int line, int column);

 private:
  void rebuild();

  std::vector<EditorDiagnostic> diagnostics_;
  QString runtimeProblem_;
};

}  // namespace openfab::ui
