#include "core/openfl/lexer.h"

#include <array>
#include <cctype>
#include <string_view>
#include <utility>

namespace openfab::openfl {
namespace {

constexpr std::pair<std::string_view, TokenKind> kKeywords[] = {
    {"fablet", TokenKind::KwFablet}, {"struct", TokenKind::KwStruct}, {"const", TokenKind::KwConst},
    {"if", TokenKind::KwIf}, {"else", TokenKind::KwElse}, {"for", TokenKind::KwFor},
    {"while", TokenKind::KwWhile}, {"do", TokenKind::KwDo}, {"break", TokenKind::KwBreak},
    {"continue", TokenKind::KwContinue}, {"return", TokenKind::KwReturn}, {"true", TokenKind::KwTrue},
    {"false", TokenKind::KwFalse}, {"out", TokenKind::KwOut}, {"in", TokenKind::KwIn},
    {"inout", TokenKind::KwInout},
};

constexpr std::pair<std::string_view, TokenKind> kAnnotations[] = {
    {"uniform", TokenKind::AtUniform}, {"Surface", TokenKind::AtSurface}, {"Volume", TokenKind::AtVolume},
    {"varying", TokenKind::AtVarying}, {"nearest", TokenKind::AtNearest},
};

// Longest match first: three-, then two-, then one-character operators.
constexpr std::pair<std::string_view, TokenKind> kPunctuation[] = {
    {"<<=", TokenKind::ShlAssign}, {">>=", TokenKind::ShrAssign},
    {"<=", TokenKind::LessEq}, {">=", TokenKind::GreaterEq}, {"==", TokenKind::EqEq},
    {"!=", TokenKind::NotEq}, {"&&", TokenKind::AmpAmp}, {"||", TokenKind::PipePipe},
    {"<<", TokenKind::Shl}, {">>", TokenKind::Shr}, {"+=", TokenKind::PlusAssign},
    {"-=", TokenKind::MinusAssign}, {"*=", TokenKind::StarAssign}, {"/=", TokenKind::SlashAssign},
    {"%=", TokenKind::PercentAssign}, {"&=", TokenKind::AmpAssign}, {"|=", TokenKind::PipeAssign},
    {"^=", TokenKind::CaretAssign}, {"++", TokenKind::PlusPlus}, {"--", TokenKind::MinusMinus},
    {"(", TokenKind::LParen}, {")", TokenKind::RParen}, {"{", TokenKind::LBrace}, {"}", TokenKind::RBrace},
    {"[", TokenKind::LBracket}, {"]", TokenKind::RBracket}, {";", TokenKind::Semicolon},
    {",", TokenKind::Comma}, {".", TokenKind::Dot}, {"?", TokenKind::Question}, {":", TokenKind::Colon},
    {"+", TokenKind::Plus}, {"-", TokenKind::Minus}, {"*", TokenKind::Star}, {"/", TokenKind::Slash},
    {"%", TokenKind::Percent}, {"&", TokenKind::Amp}, {"|", TokenKind::Pipe}, {"^", TokenKind::Caret},
    {"~", TokenKind::Tilde}, {"!", TokenKind::Bang}, {"<", TokenKind::Less}, {">", TokenKind::Greater},
    {"=", TokenKind::Assign},
};

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

class Lexer {
 public:
  Lexer(const SourceFile& source, Diagnostics& diagnostics)
      : text_(source.text()), source_(source), diagnostics_(diagnostics) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      skipSpaceAndComments();
      if (pos_ >= text_.size()) break;
      std::size_t start = pos_;
      Token token;
      if (lexOne(token)) {
        token.range = rangeOf(start, pos_ - start);
        tokens.push_back(std::move(token));
      }
    }
    Token end;
    end.range = rangeOf(text_.size(), 1);
    tokens.push_back(end);
    return tokens;
  }

 private:
  SourceRange rangeOf(std::size_t offset, std::size_t length) const {
    return {source_.locationOf(offset), static_cast<std::uint32_t>(length == 0 ? 1 : length)};
  }

  void skipSpaceAndComments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else if (text_.compare(pos_, 2, "//") == 0) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (text_.compare(pos_, 2, "/*") == 0) {
        std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string_view::npos) {
          diagnostics_.error(rangeOf(pos_, 2), "unterminated /* comment");
          pos_ = text_.size();
        } else {
          pos_ = close + 2;
        }
      } else {
        return;
      }
    }
  }

  bool lexOne(Token& token) {
    char c = text_[pos_];
    if (isIdentStart(c)) return lexWord(token);
    if (isDigit(c) || (c == '.' && pos_ + 1 < text_.size() && isDigit(text_[pos_ + 1]))) return lexNumber(token);
    if (c == '@') return lexAnnotation(token);
    for (const auto& [spelling, kind] : kPunctuation) {
      if (text_.compare(pos_, spelling.size(), spelling) == 0) {
        token.kind = kind;
        pos_ += spelling.size();
        return true;
      }
    }
    std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "\\x" + hex(c);
    diagnostics_.error(rangeOf(pos_, 1), "unexpected character '" + shown + "'");
    ++pos_;
    return false;
  }

  static std::string hex(char c) {
    static constexpr char kDigits[] = "0123456789abcdef";
    auto u = static_cast<unsigned char>(c);
    return {kDigits[u >> 4], kDigits[u & 15]};
  }

  bool lexWord(Token& token) {
    std::size_t start = pos_;
    while (pos_ < text_.size() && isIdentChar(text_[pos_])) ++pos_;
    token.text = std::string(text_.substr(start, pos_ - start));
    token.kind = TokenKind::Identifier;
    for (const auto& [spelling, kind] : kKeywords) {
      if (token.text == spelling) token.kind = kind;
    }
    return true;
  }

  bool lexAnnotation(Token& token) {
    std::size_t start = pos_++;
    while (pos_ < text_.size() && isIdentChar(text_[pos_])) ++pos_;
    std::string_view name = text_.substr(start + 1, pos_ - start - 1);
    for (const auto& [spelling, kind] : kAnnotations) {
      if (name == spelling) {
        token.kind = kind;
        return true;
      }
    }
    diagnostics_.error(rangeOf(start, pos_ - start),
                       "unknown annotation '@" + std::string(name) +
                           "' (expected @uniform, @Surface, @Volume, @varying or @nearest)");
    return false;
  }

  bool lexNumber(Token& token) {
    std::size_t start = pos_;
    bool isFloat = false;
    if (text_.compare(pos_, 2, "0x") == 0 || text_.compare(pos_, 2, "0X") == 0) {
      pos_ += 2;
      while (pos_ < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    } else {
      while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '.') {
        isFloat = true;
        ++pos_;
        while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
      }
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        std::size_t mark = pos_++;
        if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
        if (pos_ < text_.size() && isDigit(text_[pos_])) {
          isFloat = true;
          while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_;
        } else {
          pos_ = mark;  // "2e" is 2 followed by identifier e: let the parser complain
        }
      }
    }
    token.text = std::string(text_.substr(start, pos_ - start));
    token.kind = isFloat ? TokenKind::FloatLiteral : TokenKind::IntLiteral;
    if (pos_ < text_.size() && (text_[pos_] == 'f' || text_[pos_] == 'F')) {
      token.kind = TokenKind::FloatLiteral;
      ++pos_;
    } else if (!isFloat && pos_ < text_.size() && (text_[pos_] == 'u' || text_[pos_] == 'U')) {
      token.kind = TokenKind::UintLiteral;
      ++pos_;
    }
    if (pos_ < text_.size() && isIdentChar(text_[pos_])) {
      std::size_t bad = pos_;
      while (pos_ < text_.size() && isIdentChar(text_[pos_])) ++pos_;
      diagnostics_.error(rangeOf(start, pos_ - start),
                         "invalid suffix '" + std::string(text_.substr(bad, pos_ - bad)) + "' on number");
    }
    return true;
  }

  std::string_view text_;
  const SourceFile& source_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<Token> tokenize(const SourceFile& source, Diagnostics& diagnostics) {
  return Lexer(source, diagnostics).run();
}

std::string describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::End: return "end of file";
    case TokenKind::Identifier: return "identifier";
    case TokenKind::IntLiteral:
    case TokenKind::UintLiteral:
    case TokenKind::FloatLiteral: return "number";
    default: break;
  }
  for (const auto& [spelling, k] : kKeywords)
    if (k == kind) return "'" + std::string(spelling) + "'";
  for (const auto& [spelling, k] : kAnnotations)
    if (k == kind) return "'@" + std::string(spelling) + "'";
  for (const auto& [spelling, k] : kPunctuation)
    if (k == kind) return "'" + std::string(spelling) + "'";
  return "token";
}

}  // namespace openfab::openfl
