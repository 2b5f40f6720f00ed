#include <gtest/gtest.h>

#include "core/openfl/lexer.h"

namespace openfab::openfl {
namespace {

std::vector<Token> lex(const std::string& text, Diagnostics*& out) {
  static std::unique_ptr<SourceFile> source;
  static std::unique_ptr<Diagnostics> diagnostics;
  source = std::make_unique<SourceFile>("t.ofl", text);
  diagnostics = std::make_unique<Diagnostics>(*source);
  out = diagnostics.get();
  return tokenize(*source, *diagnostics);
}

TEST(Lexer, NumbersKeywordsAnnotationsAndOperators) {
  Diagnostics* d = nullptr;
  auto tokens = lex("fablet X { @uniform 1 2u 0x1F 1.5 .5 1e3 2.0f <<= >= && }", d);
  ASSERT_FALSE(d->hasErrors()) << d->formatAll();
  std::vector<TokenKind> kinds;
  for (const Token& t : tokens) kinds.push_back(t.kind);
  std::vector<TokenKind> expected{TokenKind::KwFablet,   TokenKind::Identifier,   TokenKind::LBrace,
                                  TokenKind::AtUniform,  TokenKind::IntLiteral,   TokenKind::UintLiteral,
                                  TokenKind::IntLiteral, TokenKind::FloatLiteral, TokenKind::FloatLiteral,
                                  TokenKind::FloatLiteral, TokenKind::FloatLiteral, TokenKind::ShlAssign,
                                  TokenKind::GreaterEq,  TokenKind::AmpAmp,       TokenKind::RBrace,
                                  TokenKind::End};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(tokens[6].text, "0x1F");
}

TEST(Lexer, LocationsAreOneBasedLineAndColumn) {
  Diagnostics* d = nullptr;
  auto tokens = lex("a\n  /* c\n */ bb", d);
  ASSERT_EQ(tokens.size(), 3u);
  EXPECT_EQ(tokens[1].range.begin.line, 3u);
  EXPECT_EQ(tokens[1].range.begin.column, 5u);
  EXPECT_EQ(tokens[1].range.length, 2u);
}

TEST(Lexer, ReportsBadCharactersAndKeepsGoing) {
  Diagnostics* d = nullptr;
  auto tokens = lex("a $ b # @bogus /* open", d);
  ASSERT_EQ(d->errors().size(), 4u) << d->formatAll();
  EXPECT_EQ(d->errors()[0].message, "unexpected character '$'");
  EXPECT_EQ(d->errors()[0].range.begin.column, 3u);
  EXPECT_EQ(d->errors()[2].message.find("unknown annotation '@bogus'"), 0u);
  EXPECT_EQ(d->errors()[3].message, "unterminated /* comment");
  EXPECT_EQ(tokens.size(), 3u);  // a, b, End
}

TEST(Lexer, CaretLineUnderlinesTheToken) {
  Diagnostics* d = nullptr;
  lex("float x = 3$;", d);
  ASSERT_TRUE(d->hasErrors());
  EXPECT_EQ(d->format(d->errors()[0]), "t.ofl:1:12: error: unexpected character '$'\nfloat x = 3$;\n           ^\n");
}

}  // namespace
}  // namespace openfab::openfl
