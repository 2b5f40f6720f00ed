#pragma once
// The problems list under the fablet editor: one row per diagnostic,
// "line:column  message"; activating a row (double click, Enter) asks the
// editor to jump there.
#include <vector>

#include <QListWidget>

#include "ui/editor/editor_diagnostic.h"

namespace openfab::ui {

class ProblemsList : public QListWidget {
  Q_OBJECT

 public:
  explicit ProblemsList(QWidget* parent = nullptr);
  void setDiagnostics(const std::vector<EditorDiagnostic>& diagnostics);

 Q_SIGNALS:
  void problemActivated(int line, int column);
};

}  // namespace openfab::ui
