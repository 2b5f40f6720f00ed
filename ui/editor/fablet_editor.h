#pragma once
// The fablet editor panel: the source editor with OpenFL highlighting, a
// find bar, and the problems list. About 300 ms after typing stops the
// source is compiled on a worker thread; its diagnostics are underlined and
// listed. A build without errors becomes the current build; while the text
// has errors, the last good build stays in use (and the preview with it).
#include <memory>

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include "ui/editor/fablet_compiler.h"

namespace openfab::ui {

class CodeEditor;
class FindBar;
class ProblemsList;

class FabletEditor : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kRecompileDelayMs = 300;

  explicit FabletEditor(std::shared_ptr<const FabletCompiler> compiler, QWidget* parent = nullptr);
  ~FabletEditor() override;

  // Shows a fablet; compiles it at once so its build is known.
  void setFablet(const QString& path, const QString& source);
  QString path() const { return path_; }
  QString source() const;
  bool isModified() const;
  void markSaved();

  std::shared_ptr<const FabletBuild> lastGoodBuild() const { return lastGood_; }
  const std::vector<EditorDiagnostic>& diagnostics() const;

  CodeEditor* editor() const { return editor_; }
  FindBar* findBar() const { return findBar_; }
  ProblemsList* problems() const { return problems_; }

 Q_SIGNALS:
  // A compile without errors: the new current build.
  void buildSucceeded(std::shared_ptr<const openfab::ui::FabletBuild> build);
  // A compile with errors; the last good build stays in use.
  void buildFailed(int errorCount);
  void modificationChanged(bool modified);

 private:
  void startCompile();
  void finishCompile();

  std::shared_ptr<const FabletCompiler> compiler_;
  CodeEditor* editor_;
  FindBar* findBar_;
  ProblemsList* problems_;
  QTimer timer_;
  QFutureWatcher<CompileOutcome> watcher_;
  QString path_;
  int revision_ = 0;          // bumped on every edit
  int compilingRevision_ = -1;
  std::shared_ptr<const FabletBuild> lastGood_;
};

}  // namespace openfab::ui
