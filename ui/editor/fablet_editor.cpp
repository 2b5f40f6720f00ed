#include "ui/editor/fablet_editor.h"

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "ui/editor/code_editor.h"
#include "ui/editor/find_bar.h"
#include "ui/editor/openfl_highlighter.h"
#include "ui/editor/problems_list.h"

namespace openfab::ui {

FabletEditor::FabletEditor(std::shared_ptr<const FabletCompiler> compiler, QWidget* parent)
    : QWidget(parent),
      compiler_(std::move(compiler)),
      editor_(new CodeEditor(this)),
      findBar_(new FindBar(editor_, this)),
      problems_(new ProblemsList(this)) {
  new OpenflHighlighter(editor_->document());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  auto* top = new QWidget(splitter);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  topLayout->setSpacing(0);
  topLayout->addWidget(editor_);
  topLayout->addWidget(findBar_);
  auto* bottom = new QWidget(splitter);
  auto* bottomLayout = new QVBoxLayout(bottom);
  bottomLayout->setContentsMargins(0, 0, 0, 0);
  bottomLayout->addWidget(new QLabel(tr("Problems"), bottom));
  bottomLayout->addWidget(problems_);
  splitter->addWidget(top);
  splitter->addWidget(bottom);
  splitter->setStretchFactor(0, 4);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter);

  timer_.setSingleShot(true);
  timer_.setInterval(kRecompileDelayMs);
  connect(&timer_, &QTimer::timeout, this, &FabletEditor::startCompile);
  connect(editor_->document(), &QTextDocument::contentsChange, this, [this](int, int removed, int added) {
    if (removed == 0 && added == 0) return;  // formatting only (highlighter)
    ++revision_;
    timer_.start();  // restarts: compile once typing pauses
  });
  connect(editor_->document(), &QTextDocument::modificationChanged, this, &FabletEditor::modificationChanged);
  connect(&watcher_, &QFutureWatcher<CompileOutcome>::finished, this, &FabletEditor::finishCompile);
  connect(problems_, &ProblemsList::problemActivated, editor_, &CodeEditor::goTo);
}

FabletEditor::~FabletEditor() { watcher_.waitForFinished(); }

void FabletEditor::setFablet(const QString& path, const QString& source) {
  path_ = path;
  lastGood_.reset();
  editor_->setPlainText(source);
  editor_->document()->setModified(false);
  timer_.stop();
  startCompile();
}

QString FabletEditor::source() const { return editor_->toPlainText(); }
bool FabletEditor::isModified() const { return editor_->document()->isModified(); }
void FabletEditor::markSaved() { editor_->document()->setModified(false); }
const std::vector<EditorDiagnostic>& FabletEditor::diagnostics() const { return editor_->diagnostics(); }

void FabletEditor::startCompile() {
  if (watcher_.isRunning()) return;  // finishCompile() starts the next one
  compilingRevision_ = revision_;
  const std::string path = path_.toStdString();
  const std::string text = source().toStdString();
  watcher_.setFuture(
      QtConcurrent::run([compiler = compiler_, path, text] { return compiler->compile(path, text); }));
}

void FabletEditor::finishCompile() {
  if (compilingRevision_ != revision_) {
    // The text changed during the compile; its results are stale. Compile
    // again unless the user is still typing (the timer will).
    if (!timer_.isActive()) startCompile();
    return;
  }
  CompileOutcome outcome = watcher_.result();
  editor_->setDiagnostics(outcome.diagnostics);
  problems_->setDiagnostics(outcome.diagnostics);
  if (outcome.build) {
    lastGood_ = outcome.build;
    Q_EMIT buildSucceeded(lastGood_);
  } else {
    Q_EMIT buildFailed(int(outcome.diagnostics.size()));
  }
}

}  // namespace openfab::ui
