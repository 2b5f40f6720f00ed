#pragma once
// OpenFL syntax highlighting. Each line is split by the OpenFL compiler's
// own lexer, so keywords, annotations (@uniform, @Surface, @Volume,
// @varying, @nearest), literals and built-in type names (float..float4,
// int, ImageTexture2D, Material, MaterialComposition, SurfaceAttributes,
// VolumeAttributes, ...) are coloured exactly as the compiler reads them.
// Comments, which the lexer skips, are found here, including /* */ blocks
// that span lines (carried in the block state).
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace openfab::ui {

class OpenflHighlighter : public QSyntaxHighlighter {
  Q_OBJECT

 public:
  explicit OpenflHighlighter(QTextDocument* document);

 protected:
  void highlightBlock(const QString& text) override;

 private:
  QTextCharFormat keyword_, annotation_, type_, number_, comment_;
};

}  // namespace openfab::ui
