#pragma once
// Incremental find for the fablet editor: Ctrl+F opens it, Enter / F3 finds
// the next match, Shift+Enter / Shift+F3 the previous one (wrapping around),
// Escape closes it and returns to the text.
#include <QWidget>

class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace openfab::ui {

class FindBar : public QWidget {
  Q_OBJECT

 public:
  FindBar(QPlainTextEdit* editor, QWidget* parent = nullptr);

  void open();
  // Returns false (and says so) when the text does not occur.
  bool findNext(bool backwards = false);
  QLineEdit* input() const { return input_; }

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QPlainTextEdit* editor_;
  QLineEdit* input_;
  QLabel* status_;
};

}  // namespace openfab::ui
