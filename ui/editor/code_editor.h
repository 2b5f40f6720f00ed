#pragma once
// The fablet source editor: a plain-text editor with a line-number gutter,
// wavy red underlines under compiler diagnostics (their message as a tool
// tip), and navigation to a line and column. Undo/redo come from
// QPlainTextEdit (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y).
#include <vector>

#include <QPlainTextEdit>

#include "ui/editor/editor_diagnostic.h"

namespace openfab::ui {

class CodeEditor : public QPlainTextEdit {
  Q_OBJECT

 public:
  explicit CodeEditor(QWidget* parent = nullptr);

  void setDiagnostics(std::vector<EditorDiagnostic> diagnostics);
  const std::vector<EditorDiagnostic>& diagnostics() const { return diagnostics_; }
  // Moves the cursor to a 1-based line and column and shows it.
  void goTo(int line, int column);

  int lineNumberAreaWidth() const;
  void paintLineNumbers(QPaintEvent* event);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void refreshSelections();
  QTextCursor rangeCursor(const EditorDiagnostic& d) const;

  QWidget* lineNumberArea_;
  std::vector<EditorDiagnostic> diagnostics_;
};

}  // namespace openfab::ui
