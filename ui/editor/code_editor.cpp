#include "ui/editor/code_editor.h"

#include <QFontDatabase>
#include <QHelpEvent>
#include <QPainter>
#include <QTextBlock>
#include <QToolTip>

namespace openfab::ui {
namespace {

// The gutter delegates its painting to the editor, which knows the blocks.
class LineNumberArea : public QWidget {
 public:
  explicit LineNumberArea(CodeEditor* editor) : QWidget(editor), editor_(editor) {}
  QSize sizeHint() const override { return {editor_->lineNumberAreaWidth(), 0}; }

 protected:
  void paintEvent(QPaintEvent* event) override { editor_->paintLineNumbers(event); }

 private:
  CodeEditor* editor_;
};

}  // namespace

CodeEditor::CodeEditor(QWidget* parent) : QPlainTextEdit(parent), lineNumberArea_(new LineNumberArea(this)) {
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  setLineWrapMode(QPlainTextEdit::NoWrap);
  setTabStopDistance(fontMetrics().horizontalAdvance(' ') * 4);
  connect(this, &QPlainTextEdit::blockCountChanged, this,
          [this] { setViewportMargins(lineNumberAreaWidth(), 0, 0, 0); });
  connect(this, &QPlainTextEdit::updateRequest, this, [this](const QRect& rect, int dy) {
    if (dy != 0)
      lineNumberArea_->scroll(0, dy);
    else
      lineNumberArea_->update(0, rect.y(), lineNumberArea_->width(), rect.height());
  });
  connect(this, &QPlainTextEdit::cursorPositionChanged, this, &CodeEditor::refreshSelections);
  setViewportMargins(lineNumberAreaWidth(), 0, 0, 0);
}

int CodeEditor::lineNumberAreaWidth() const {
  int digits = 1;
  for (int max = std::max(1, blockCount()); max >= 10; max /= 10) ++digits;
  return 10 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(digits, 3);
}

void CodeEditor::resizeEvent(QResizeEvent* event) {
  QPlainTextEdit::resizeEvent(event);
  const QRect r = contentsRect();
  lineNumberArea_->setGeometry(QRect(r.left(), r.top(), lineNumberAreaWidth(), r.height()));
}

void CodeEditor::paintLineNumbers(QPaintEvent* event) {
  QPainter painter(lineNumberArea_);
  painter.fillRect(event->rect(), QColor(238, 238, 242));
  QSet<int> errorLines;
  for (const auto& d : diagnostics_) errorLines.insert(d.line);
  QTextBlock block = firstVisibleBlock();
  int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
  while (block.isValid() && top <= event->rect().bottom()) {
    const int bottom = top + qRound(blockBoundingRect(block).height());
    if (block.isVisible() && bottom >= event->rect().top()) {
      const int line = block.blockNumber() + 1;
      painter.setPen(errorLines.contains(line) ? QColor(200, 30, 30) : QColor(130, 130, 140));
      painter.drawText(0, top, lineNumberArea_->width() - 5, fontMetrics().height(), Qt::AlignRight,
                       QString::number(line));
    }
    block = block.next();
    top = bottom;
  }
}

QTextCursor CodeEditor::rangeCursor(const EditorDiagnostic& d) const {
  const QTextBlock block = document()->findBlockByNumber(std::max(0, d.line - 1));
  QTextCursor cursor(block);
  const int start = std::min(std::max(0, d.column - 1), std::max(0, block.length() - 1));
  cursor.setPosition(block.position() + start);
  // An error at the end of a line still needs something visible to mark.
  const int length = std::max(1, std::min(d.length, block.length() - 1 - start));
  cursor.setPosition(block.position() + start + length, QTextCursor::KeepAnchor);
  return cursor;
}

void CodeEditor::setDiagnostics(std::vector<EditorDiagnostic> diagnostics) {
  diagnostics_ = std::move(diagnostics);
  refreshSelections();
  lineNumberArea_->update();
}

void CodeEditor::refreshSelections() {
  QList<QTextEdit::ExtraSelection> selections;
  QTextEdit::ExtraSelection current;
  current.format.setBackground(QColor(245, 247, 255));
  current.format.setProperty(QTextFormat::FullWidthSelection, true);
  current.cursor = textCursor();
  current.cursor.clearSelection();
  selections.append(current);
  for (const auto& d : diagnostics_) {
    QTextEdit::ExtraSelection underline;
    underline.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    underline.format.setUnderlineColor(QColor(220, 30, 30));
    underline.format.setToolTip(d.message);
    underline.cursor = rangeCursor(d);
    selections.append(underline);
  }
  setExtraSelections(selections);
}

void CodeEditor::goTo(int line, int column) {
  QTextCursor cursor(document()->findBlockByNumber(std::max(0, line - 1)));
  cursor.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor, std::max(0, column - 1));
  setTextCursor(cursor);
  centerCursor();
  setFocus();
}

bool CodeEditor::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QTextCursor at = cursorForPosition(viewport()->mapFromParent(help->pos()));
    for (const auto& d : diagnostics_) {
      const QTextCursor range = rangeCursor(d);
      if (at.position() >= range.selectionStart() && at.position() <= range.selectionEnd()) {
        QToolTip::showText(help->globalPos(), d.message, this);
        return true;
      }
    }
    QToolTip::hideText();
    return true;
  }
  return QPlainTextEdit::event(event);
}

}  // namespace openfab::ui
