#include "core/openfl/parser.h"

#include <set>
#include <string>

namespace openfab::openfl {
namespace {

// Deep enough for any real fablet, shallow enough for an 8 MB stack even
// with sanitizers.
constexpr int kMaxNesting = 200;

// Thrown to abandon the current statement or item; caught at the
// resynchronisation points, never escapes parseFablet.
struct SyntaxError {};

int binaryPrecedence(TokenKind k) {
  switch (k) {
    case TokenKind::PipePipe: return 1;
    case TokenKind::AmpAmp: return 2;
    case TokenKind::Pipe: return 3;
    case TokenKind::Caret: return 4;
    case TokenKind::Amp: return 5;
    case TokenKind::EqEq:
    case TokenKind::NotEq: return 6;
    case TokenKind::Less:
    case TokenKind::Greater:
    case TokenKind::LessEq:
    case TokenKind::GreaterEq: return 7;
    case TokenKind::Shl:
    case TokenKind::Shr: return 8;
    case TokenKind::Plus:
    case TokenKind::Minus: return 9;
    case TokenKind::Star:
    case TokenKind::Slash:
    case TokenKind::Percent: return 10;
    default: return 0;
  }
}

bool isAssignment(TokenKind k) {
  switch (k) {
    case TokenKind::Assign:
    case TokenKind::PlusAssign:
    case TokenKind::MinusAssign:
    case TokenKind::StarAssign:
    case TokenKind::SlashAssign:
    case TokenKind::PercentAssign:
    case TokenKind::AmpAssign:
    case TokenKind::PipeAssign:
    case TokenKind::CaretAssign:
    case TokenKind::ShlAssign:
    case TokenKind::ShrAssign: return true;
    default: return false;
  }
}

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, Diagnostics& diagnostics) : tokens_(tokens), diagnostics_(diagnostics) {}

  std::unique_ptr<FabletDecl> run() {
    auto fablet = std::make_unique<FabletDecl>();
    try {
      expect(TokenKind::KwFablet, "a fablet starts with 'fablet Name {'");
      fablet->range = peek().range;
      fablet->name = expect(TokenKind::Identifier, "expected the fablet's name").text;
      expect(TokenKind::LBrace, "expected '{' after the fablet's name");
    } catch (const SyntaxError&) {
      return nullptr;
    }
    while (!at(TokenKind::RBrace) && !at(TokenKind::End)) parseItem(*fablet);
    if (at(TokenKind::End)) {
      error(peek().range, "missing '}' at the end of fablet '" + fablet->name + "'");
    } else {
      next();
      if (!at(TokenKind::End)) error(peek().range, "unexpected " + describe(peek().kind) + " after the fablet's closing '}'");
    }
    return fablet;
  }

 private:
  // ---- token helpers ----
  const Token& peek(std::size_t ahead = 0) const {
    std::size_t i = std::min(pos_ + ahead, tokens_.size() - 1);
    return tokens_[i];
  }
  bool at(TokenKind k) const { return peek().kind == k; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool accept(TokenKind k) {
    if (!at(k)) return false;
    next();
    return true;
  }
  const Token& expect(TokenKind k, const std::string& message) {
    if (!at(k)) {
      error(peek().range, message + ", found " + describe(peek().kind));
      throw SyntaxError{};
    }
    return next();
  }
  void error(SourceRange range, std::string message) { diagnostics_.error(range, std::move(message)); }

  bool isTypeName(const Token& t) const {
    return t.kind == TokenKind::Identifier && (builtinTypeNamed(t.text) || structNames_.count(t.text));
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxNesting) {
        parser.error(parser.peek().range, "nesting too deep (more than " + std::to_string(kMaxNesting) + " levels)");
        --parser.depth_;
        throw SyntaxError{};
      }
    }
    ~DepthGuard() { --parser.depth_; }
    Parser& parser;
  };

  // Skips to just after the next ';' at this nesting level, or to a '}'
  // closing it (left in place for the caller).
  void synchronize() {
    int braces = 0;
    while (!at(TokenKind::End)) {
      if (at(TokenKind::LBrace)) ++braces;
      if (at(TokenKind::RBrace)) {
        if (braces == 0) return;
        if (--braces == 0) {
          next();
          return;
        }
      }
      if (at(TokenKind::Semicolon) && braces == 0) {
        next();
        return;
      }
      next();
    }
  }

  // ---- items ----
  void parseItem(FabletDecl& fablet) {
    std::size_t start = pos_;
    try {
      switch (peek().kind) {
        case TokenKind::AtUniform: parseUniforms(fablet); return;
        case TokenKind::AtSurface: parsePhase(fablet.surface, Phase::Surface); return;
        case TokenKind::AtVolume: parsePhase(fablet.volume, Phase::Volume); return;
        case TokenKind::KwConst: {
          next();
          std::vector<VarDecl> decls = parseDeclarators(parseType(), true);
          expect(TokenKind::Semicolon, "expected ';' after a constant");
          for (VarDecl& d : decls) {
            fablet.order.push_back({ItemKind::Constant, fablet.constants.size()});
            fablet.constants.push_back(std::move(d));
          }
          return;
        }
        case TokenKind::KwStruct: parseStruct(fablet); return;
        default: break;
      }
      if (isTypeName(peek())) {
        parseFunction(fablet);
        return;
      }
      error(peek().range, "expected @uniform, @Surface, @Volume, a constant, a struct or a function, found " +
                              describe(peek().kind));
      throw SyntaxError{};
    } catch (const SyntaxError&) {
      synchronize();
      if (pos_ == start) next();  // always make progress
    }
  }

  void parseUniforms(FabletDecl& fablet) {
    next();
    expect(TokenKind::LBrace, "expected '{' after @uniform");
    while (!at(TokenKind::RBrace) && !at(TokenKind::End)) {
      try {
        std::vector<VarDecl> decls = parseDeclarators(parseType(), false);
        for (VarDecl& d : decls) {
          if (d.init) error(d.init->range, "uniform '" + d.name + "' cannot have an initializer; its value is bound by the fab world");
          fablet.uniforms.push_back(std::move(d));
        }
        expect(TokenKind::Semicolon, "expected ';' after a uniform");
      } catch (const SyntaxError&) {
        synchronize();
      }
    }
    expect(TokenKind::RBrace, "expected '}' closing @uniform");
    accept(TokenKind::Semicolon);
  }

  void parseStruct(FabletDecl& fablet) {
    next();
    auto decl = std::make_unique<StructDecl>();
    decl->range = peek().range;
    decl->name = expect(TokenKind::Identifier, "expected the struct's name").text;
    structNames_.insert(decl->name);
    expect(TokenKind::LBrace, "expected '{' after the struct's name");
    while (!at(TokenKind::RBrace) && !at(TokenKind::End)) {
      std::vector<VarDecl> fields = parseDeclarators(parseType(), false);
      for (VarDecl& f : fields) {
        if (f.init) error(f.init->range, "struct fields cannot have initializers");
        decl->fields.push_back(std::move(f));
      }
      expect(TokenKind::Semicolon, "expected ';' after a struct field");
    }
    expect(TokenKind::RBrace, "expected '}' closing the struct");
    expect(TokenKind::Semicolon, "expected ';' after the struct's '}'");
    fablet.order.push_back({ItemKind::Struct, fablet.structs.size()});
    fablet.structs.push_back(std::move(decl));
  }

  void parseFunction(FabletDecl& fablet) {
    auto fn = std::make_unique<FunctionDecl>();
    fn->returnSyntax = parseType();
    fn->range = peek().range;
    fn->name = expect(TokenKind::Identifier, "expected a function name after its return type").text;
    expect(TokenKind::LParen, "expected '(' after the function name");
    if (!at(TokenKind::RParen)) {
      do {
        fn->params.push_back(parseParam(false));
      } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::RParen, "expected ')' after the parameters");
    fn->body = parseBlock();
    fablet.order.push_back({ItemKind::Function, fablet.functions.size()});
    fablet.functions.push_back(std::move(fn));
  }

  void parsePhase(PhaseDecl& phase, Phase which) {
    const char* name = which == Phase::Surface ? "@Surface" : "@Volume";
    if (phase.present) error(peek().range, std::string("second ") + name + " phase; a fablet has at most one");
    phase.present = true;
    phase.phase = which;
    phase.range = next().range;
    phase.varyings.clear();
    expect(TokenKind::LParen, std::string("expected '(' after ") + name);
    if (accept(TokenKind::AtVarying)) {
      expect(TokenKind::LBrace, "expected '{' after @varying");
      if (!at(TokenKind::RBrace)) {
        do {
          phase.varyings.push_back(parseParam(true));
        } while (accept(TokenKind::Comma));
      }
      expect(TokenKind::RBrace, "expected '}' closing @varying (varyings are separated by ',')");
    }
    expect(TokenKind::RParen, std::string("expected ')' after ") + name + "'s @varying block");
    phase.body = parseBlock();
  }

  Param parseParam(bool varying) {
    Param p;
    if (varying && accept(TokenKind::AtNearest)) p.nearest = true;
    if (accept(TokenKind::KwOut)) p.direction = ParamDirection::Out;
    else if (accept(TokenKind::KwInout)) p.direction = ParamDirection::Inout;
    else accept(TokenKind::KwIn);
    if (!p.nearest && varying && accept(TokenKind::AtNearest)) p.nearest = true;
    p.typeSyntax = parseType();
    p.range = peek().range;
    p.name = expect(TokenKind::Identifier, "expected a parameter name").text;
    parseArraySuffix(p.typeSyntax);
    return p;
  }

  TypeSyntax parseType() {
    TypeSyntax t;
    t.range = peek().range;
    if (!at(TokenKind::Identifier)) {
      error(peek().range, "expected a type, found " + describe(peek().kind));
      throw SyntaxError{};
    }
    t.name = next().text;
    return t;
  }

  void parseArraySuffix(TypeSyntax& t) {
    while (accept(TokenKind::LBracket)) {
      t.arraySizes.push_back(parseExpression());
      expect(TokenKind::RBracket, "expected ']' after the array size");
    }
  }

  std::vector<VarDecl> parseDeclarators(const TypeSyntax& type, bool isConst) {
    std::vector<VarDecl> decls;
    do {
      VarDecl d;
      d.isConst = isConst;
      d.range = peek().range;
      d.name = expect(TokenKind::Identifier, "expected a name in the declaration").text;
      d.typeSyntax.name = type.name;
      d.typeSyntax.range = type.range;
      parseArraySuffix(d.typeSyntax);
      if (accept(TokenKind::Assign)) d.init = parseAssignment();
      else if (isConst) error(d.range, "constant '" + d.name + "' needs an initializer");
      decls.push_back(std::move(d));
    } while (accept(TokenKind::Comma));
    return decls;
  }

  // ---- statements ----
  StmtPtr makeStmt(StmtKind kind, SourceRange range) {
    auto s = std::make_unique<Stmt>();
    s->kind = kind;
    s->range = range;
    return s;
  }

  StmtPtr parseBlock() {
    DepthGuard guard(*this);
    auto block = makeStmt(StmtKind::Block, peek().range);
    expect(TokenKind::LBrace, "expected '{'");
    while (!at(TokenKind::RBrace) && !at(TokenKind::End)) {
      std::size_t start = pos_;
      try {
        block->body.push_back(parseStatement());
      } catch (const SyntaxError&) {
        synchronize();
        if (pos_ == start) next();
      }
    }
    expect(TokenKind::RBrace, "expected '}' closing the block");
    return block;
  }

  StmtPtr parseStatement() {
    DepthGuard guard(*this);
    SourceRange range = peek().range;
    switch (peek().kind) {
      case TokenKind::LBrace: return parseBlock();
      case TokenKind::Semicolon: next(); return makeStmt(StmtKind::Empty, range);
      case TokenKind::KwIf: {
        next();
        auto s = makeStmt(StmtKind::If, range);
        expect(TokenKind::LParen, "expected '(' after 'if'");
        s->expr = parseExpression();
        expect(TokenKind::RParen, "expected ')' after the if condition");
        s->then = parseStatement();
        if (accept(TokenKind::KwElse)) s->otherwise = parseStatement();
        return s;
      }
      case TokenKind::KwWhile: {
        next();
        auto s = makeStmt(StmtKind::While, range);
        expect(TokenKind::LParen, "expected '(' after 'while'");
        s->expr = parseExpression();
        expect(TokenKind::RParen, "expected ')' after the while condition");
        s->then = parseStatement();
        return s;
      }
      case TokenKind::KwDo: {
        next();
        auto s = makeStmt(StmtKind::DoWhile, range);
        s->then = parseStatement();
        expect(TokenKind::KwWhile, "expected 'while' after the do body");
        expect(TokenKind::LParen, "expected '(' after 'while'");
        s->expr = parseExpression();
        expect(TokenKind::RParen, "expected ')' after the while condition");
        expect(TokenKind::Semicolon, "expected ';' after do-while");
        return s;
      }
      case TokenKind::KwFor: return parseFor();
      case TokenKind::KwBreak:
      case TokenKind::KwContinue: {
        auto s = makeStmt(at(TokenKind::KwBreak) ? StmtKind::Break : StmtKind::Continue, range);
        next();
        expect(TokenKind::Semicolon, "expected ';'");
        return s;
      }
      case TokenKind::KwReturn: {
        next();
        auto s = makeStmt(StmtKind::Return, range);
        if (!at(TokenKind::Semicolon)) s->expr = parseExpression();
        expect(TokenKind::Semicolon, "expected ';' after return");
        return s;
      }
      default: break;
    }
    StmtPtr s = parseSimpleStatement();
    expect(TokenKind::Semicolon, "expected ';' after the statement");
    return s;
  }

  // A declaration or an expression, without its ';' (shared with for-init).
  StmtPtr parseSimpleStatement() {
    SourceRange range = peek().range;
    bool isConst = accept(TokenKind::KwConst);
    if (isConst || (isTypeName(peek()) && peek(1).kind == TokenKind::Identifier)) {
      auto s = makeStmt(StmtKind::Declaration, range);
      s->decls = parseDeclarators(parseType(), isConst);
      return s;
    }
    if (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier) {
      error(peek().range, "unknown type '" + peek().text + "'");
      throw SyntaxError{};
    }
    auto s = makeStmt(StmtKind::Expression, range);
    s->expr = parseExpression();
    return s;
  }

  StmtPtr parseFor() {
    auto s = makeStmt(StmtKind::For, next().range);
    expect(TokenKind::LParen, "expected '(' after 'for'");
    if (!at(TokenKind::Semicolon)) s->init = parseSimpleStatement();
    expect(TokenKind::Semicolon, "expected ';' after the for initializer");
    if (!at(TokenKind::Semicolon)) s->expr = parseExpression();
    expect(TokenKind::Semicolon, "expected ';' after the for condition");
    if (!at(TokenKind::RParen)) s->step = parseExpression();
    expect(TokenKind::RParen, "expected ')' after the for clauses");
    s->then = parseStatement();
    return s;
  }

  // ---- expressions ----
  ExprPtr makeExpr(ExprKind kind, SourceRange range) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = range;
    return e;
  }

  ExprPtr parseExpression() { return parseAssignment(); }

  ExprPtr parseAssignment() {
    DepthGuard guard(*this);
    ExprPtr lhs = parseTernary();
    if (isAssignment(peek().kind)) {
      const Token& op = next();
      auto e = makeExpr(ExprKind::Assign, op.range);
      e->op = op.kind;
      e->args.push_back(std::move(lhs));
      e->args.push_back(parseAssignment());
      return e;
    }
    return lhs;
  }

  ExprPtr parseTernary() {
    ExprPtr cond = parseBinary(1);
    if (!at(TokenKind::Question)) return cond;
    auto e = makeExpr(ExprKind::Ternary, next().range);
    e->args.push_back(std::move(cond));
    e->args.push_back(parseAssignment());
    expect(TokenKind::Colon, "expected ':' in the conditional expression");
    e->args.push_back(parseAssignment());
    return e;
  }

  // Left-associative chains (a + b + c ..., a.x[0].y ...) build trees as
  // deep as they are long, so each link counts as one level of nesting.
  struct ChainGuard {
    explicit ChainGuard(Parser& p) : parser(p) {}
    void link() {
      DepthGuard check(parser);  // reports and throws when too deep
      ++parser.depth_;
      ++links;
    }
    ~ChainGuard() { parser.depth_ -= links; }
    Parser& parser;
    int links = 0;
  };

  ExprPtr parseBinary(int minPrecedence) {
    ExprPtr lhs = parseUnary();
    ChainGuard chain(*this);
    while (true) {
      int prec = binaryPrecedence(peek().kind);
      if (prec == 0 || prec < minPrecedence) return lhs;
      chain.link();
      const Token& op = next();
      auto e = makeExpr(ExprKind::Binary, op.range);
      e->op = op.kind;
      e->args.push_back(std::move(lhs));
      e->args.push_back(parseBinary(prec + 1));
      lhs = std::move(e);
    }
  }

  ExprPtr parseUnary() {
    DepthGuard guard(*this);
    switch (peek().kind) {
      case TokenKind::Minus:
      case TokenKind::Plus:
      case TokenKind::Bang:
      case TokenKind::Tilde: {
        const Token& op = next();
        auto e = makeExpr(ExprKind::Unary, op.range);
        e->op = op.kind;
        e->args.push_back(parseUnary());
        return e;
      }
      case TokenKind::PlusPlus:
      case TokenKind::MinusMinus: {
        const Token& op = next();
        auto e = makeExpr(ExprKind::IncDec, op.range);
        e->op = op.kind;
        e->args.push_back(parseUnary());
        return e;
      }
      default: return parsePostfix(parsePrimary());
    }
  }

  std::vector<ExprPtr> parseArguments() {
    std::vector<ExprPtr> args;
    expect(TokenKind::LParen, "expected '('");
    if (!at(TokenKind::RParen)) {
      do {
        args.push_back(parseAssignment());
      } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::RParen, "expected ')' after the arguments");
    return args;
  }

  ExprPtr parsePostfix(ExprPtr base) {
    ChainGuard chain(*this);
    while (true) {
      if (at(TokenKind::Dot) || at(TokenKind::LBracket) || at(TokenKind::PlusPlus) || at(TokenKind::MinusMinus)) chain.link();
      if (at(TokenKind::Dot)) {
        next();
        const Token& member = expect(TokenKind::Identifier, "expected a member name after '.'");
        if (at(TokenKind::LParen)) {
          auto e = makeExpr(ExprKind::MethodCall, member.range);
          e->name = member.text;
          e->args.push_back(std::move(base));
          for (ExprPtr& a : parseArguments()) e->args.push_back(std::move(a));
          base = std::move(e);
        } else {
          auto e = makeExpr(ExprKind::Member, member.range);
          e->name = member.text;
          e->args.push_back(std::move(base));
          base = std::move(e);
        }
      } else if (at(TokenKind::LBracket)) {
        auto e = makeExpr(ExprKind::Index, next().range);
        e->args.push_back(std::move(base));
        e->args.push_back(parseExpression());
        expect(TokenKind::RBracket, "expected ']' after the index");
        base = std::move(e);
      } else if (at(TokenKind::PlusPlus) || at(TokenKind::MinusMinus)) {
        const Token& op = next();
        auto e = makeExpr(ExprKind::IncDec, op.range);
        e->op = op.kind;
        e->postfix = true;
        e->args.push_back(std::move(base));
        base = std::move(e);
      } else {
        return base;
      }
    }
  }

  ExprPtr parsePrimary() {
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::IntLiteral:
      case TokenKind::UintLiteral:
      case TokenKind::FloatLiteral: {
        next();
        ExprKind kind = t.kind == TokenKind::IntLiteral    ? ExprKind::IntLiteral
                        : t.kind == TokenKind::UintLiteral ? ExprKind::UintLiteral
                                                           : ExprKind::FloatLiteral;
        auto e = makeExpr(kind, t.range);
        e->name = t.text;
        return e;
      }
      case TokenKind::KwTrue:
      case TokenKind::KwFalse: {
        next();
        auto e = makeExpr(ExprKind::BoolLiteral, t.range);
        e->name = t.kind == TokenKind::KwTrue ? "true" : "false";
        return e;
      }
      case TokenKind::Identifier: {
        next();
        if (at(TokenKind::LParen)) {
          auto e = makeExpr(ExprKind::Call, t.range);
          e->name = t.text;
          e->args = parseArguments();
          return e;
        }
        auto e = makeExpr(ExprKind::Name, t.range);
        e->name = t.text;
        return e;
      }
      case TokenKind::LParen: {
        next();
        ExprPtr inner = parseExpression();
        expect(TokenKind::RParen, "expected ')'");
        return inner;
      }
      default:
        error(t.range, "expected an expression, found " + describe(t.kind));
        throw SyntaxError{};
    }
  }

  const std::vector<Token>& tokens_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::set<std::string> structNames_;
};

}  // namespace

std::unique_ptr<FabletDecl> parseFablet(const std::vector<Token>& tokens, Diagnostics& diagnostics) {
  return Parser(tokens, diagnostics).run();
}

}  // namespace openfab::openfl
