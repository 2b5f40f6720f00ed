#include "ui/editor/openfl_highlighter.h"

#include "core/openfl/diagnostics.h"
#include "core/openfl/lexer.h"
#include "core/openfl/types.h"

namespace openfab::ui {
namespace {

constexpr int kInBlockComment = 1;

QTextCharFormat charFormat(const QColor& color, bool bold = false, bool italic = false) {
  QTextCharFormat f;
  f.setForeground(color);
  if (bold) f.setFontWeight(QFont::Bold);
  f.setFontItalic(italic);
  return f;
}

bool isKeyword(openfl::TokenKind k) {
  return k >= openfl::TokenKind::KwFablet && k <= openfl::TokenKind::KwInout;
}
bool isAnnotation(openfl::TokenKind k) {
  return k >= openfl::TokenKind::AtUniform && k <= openfl::TokenKind::AtNearest;
}
bool isNumber(openfl::TokenKind k) {
  return k == openfl::TokenKind::IntLiteral || k == openfl::TokenKind::UintLiteral ||
         k == openfl::TokenKind::FloatLiteral;
}

}  // namespace

OpenflHighlighter::OpenflHighlighter(QTextDocument* document)
    : QSyntaxHighlighter(document),
      keyword_(charFormat(QColor(0, 60, 170), true)),
      annotation_(charFormat(QColor(150, 40, 160), true)),
      type_(charFormat(QColor(0, 120, 110), true)),
      number_(charFormat(QColor(170, 90, 0))),
      comment_(charFormat(QColor(110, 120, 110), false, true)) {}

void OpenflHighlighter::highlightBlock(const QString& text) {
  // Mask comments with spaces (keeping columns) before lexing the rest.
  QString code = text;
  int i = 0;
  bool inBlock = previousBlockState() == kInBlockComment;
  while (i < code.size()) {
    if (inBlock) {
      const int end = code.indexOf("*/", i);
      const int stop = end < 0 ? code.size() : end + 2;
      setFormat(i, stop - i, comment_);
      code.replace(i, stop - i, QString(stop - i, ' '));
      i = stop;
      inBlock = end < 0;
      continue;
    }
    const int line = code.indexOf("//", i);
    const int block = code.indexOf("/*", i);
    if (line >= 0 && (block < 0 || line < block)) {
      setFormat(line, code.size() - line, comment_);
      code.truncate(line);
      break;
    }
    if (block < 0) break;
    i = block;
    inBlock = true;
  }
  setCurrentBlockState(inBlock ? kInBlockComment : 0);

  const openfl::SourceFile source("", code.toStdString());
  openfl::Diagnostics ignored(source);  // errors are the compiler's job
  for (const openfl::Token& token : openfl::tokenize(source, ignored)) {
    const int start = int(token.range.begin.column) - 1;
    const int length = int(token.range.length);
    if (isKeyword(token.kind)) {
      setFormat(start, length, keyword_);
    } else if (isAnnotation(token.kind)) {
      setFormat(start, length, annotation_);
    } else if (isNumber(token.kind)) {
      setFormat(start, length, number_);
    } else if (token.kind == openfl::TokenKind::Identifier && openfl::builtinTypeNamed(token.text)) {
      setFormat(start, length, type_);
    }
  }
}

}  // namespace openfab::ui
