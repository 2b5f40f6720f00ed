#include "ui/editor/find_bar.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QShortcut>
#include <QToolButton>

namespace openfab::ui {

FindBar::FindBar(QPlainTextEdit* editor, QWidget* parent)
    : QWidget(parent), editor_(editor), input_(new QLineEdit(this)), status_(new QLabel(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(new QLabel(tr("Find:"), this));
  input_->setPlaceholderText(tr("text in the fablet"));
  input_->setClearButtonEnabled(true);
  layout->addWidget(input_, 1);
  auto* previous = new QToolButton(this);
  previous->setText(tr("Previous"));
  auto* next = new QToolButton(this);
  next->setText(tr("Next"));
  auto* close = new QToolButton(this);
  close->setText(tr("Close"));
  layout->addWidget(previous);
  layout->addWidget(next);
  layout->addWidget(status_);
  layout->addWidget(close);
  connect(next, &QToolButton::clicked, this, [this] { findNext(false); });
  connect(previous, &QToolButton::clicked, this, [this] { findNext(true); });
  connect(close, &QToolButton::clicked, this, [this] {
    hide();
    editor_->setFocus();
  });
  connect(input_, &QLineEdit::returnPressed, this, [this] { findNext(false); });
  auto* find = new QShortcut(QKeySequence::Find, editor_);
  find->setContext(Qt::WidgetWithChildrenShortcut);
  connect(find, &QShortcut::activated, this, &FindBar::open);
  auto* again = new QShortcut(QKeySequence::FindNext, editor_);
  connect(again, &QShortcut::activated, this, [this] { findNext(false); });
  auto* back = new QShortcut(QKeySequence::FindPrevious, editor_);
  connect(back, &QShortcut::activated, this, [this] { findNext(true); });
  hide();
}

void FindBar::open() {
  const QString selected = editor_->textCursor().selectedText();
  if (!selected.isEmpty() && !selected.contains(QChar::ParagraphSeparator)) input_->setText(selected);
  show();
  input_->setFocus();
  input_->selectAll();
}

bool FindBar::findNext(bool backwards) {
  const QString text = input_->text();
  if (text.isEmpty()) return false;
  const QTextDocument::FindFlags flags = backwards ? QTextDocument::FindBackward : QTextDocument::FindFlags();
  if (editor_->find(text, flags)) {
    status_->clear();
    return true;
  }
  // Wrap around: search again from the other end of the document.
  const QTextCursor keep = editor_->textCursor();
  QTextCursor wrap(editor_->document());
  wrap.movePosition(backwards ? QTextCursor::End : QTextCursor::Start);
  editor_->setTextCursor(wrap);
  if (editor_->find(text, flags)) {
    status_->setText(tr("wrapped"));
    return true;
  }
  editor_->setTextCursor(keep);
  status_->setText(tr("not found"));
  return false;
}

void FindBar::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    hide();
    editor_->setFocus();
    return;
  }
  if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) &&
      (event->modifiers() & Qt::ShiftModifier)) {
    findNext(true);
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace openfab::ui
