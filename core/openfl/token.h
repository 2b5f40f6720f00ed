#pragma once
// Tokens of OpenFL. Type names are ordinary identifiers here; the parser
// recognises them through the type table, which keeps the lexer small.
#include <cstdint>
#include <string>

#include "core/openfl/source_file.h"

namespace openfab::openfl {

enum class TokenKind : std::uint8_t {
  End,
  Identifier,
  IntLiteral,    // 12, 0x1F
  UintLiteral,   // 12u
  FloatLiteral,  // 1.0, .5, 1e-3, 2.0f
  // keywords
  KwFablet, KwStruct, KwConst, KwIf, KwElse, KwFor, KwWhile, KwDo, KwBreak, KwContinue, KwReturn,
  KwTrue, KwFalse, KwOut, KwIn, KwInout,
  // annotations
  AtUniform, AtSurface, AtVolume, AtVarying, AtNearest,
  // punctuation
  LParen, RParen, LBrace, RBrace, LBracket, RBracket, Semicolon, Comma, Dot, Question, Colon,
  Plus, Minus, Star, Slash, Percent, Amp, Pipe, Caret, Tilde, Bang,
  Less, Greater, LessEq, GreaterEq, EqEq, NotEq, AmpAmp, PipePipe, Shl, Shr,
  Assign, PlusAssign, MinusAssign, StarAssign, SlashAssign, PercentAssign,
  AmpAssign, PipeAssign, CaretAssign, ShlAssign, ShrAssign,
  PlusPlus, MinusMinus,
};

struct Token {
  TokenKind kind = TokenKind::End;
  SourceRange range;
  std::string text;  // identifier spelling or literal digits
};

// A short human name for messages: "'{'", "identifier", "end of file".
std::string describe(TokenKind kind);

}  // namespace openfab::openfl
