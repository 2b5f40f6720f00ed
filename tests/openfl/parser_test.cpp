#include <gtest/gtest.h>

#include "core/openfl/lexer.h"
#include "core/openfl/parser.h"

namespace openfab::openfl {
namespace {

struct Parsed {
  SourceFile source;
  Diagnostics diagnostics{source};
  std::unique_ptr<FabletDecl> fablet;
  explicit Parsed(const std::string& text) : source("p.ofl", text) {
    fablet = parseFablet(tokenize(source, diagnostics), diagnostics);
  }
};

TEST(Parser, ReadsUniformsConstantsFunctionsAndPhases) {
  Parsed p(R"(fablet F {
    @uniform { float a, b; Material m; float w[3]; }
    const int K = 2;
    struct S { float x; };
    float twice(float v) { return v * 2.0; }
    @Surface(@varying { SurfaceAttributes attr, float2 uv, out float2 uvOut }) { uvOut = uv; return attr.n * a; }
    @Volume(@varying { VolumeAttributes attr, @nearest float2 uv }) { MaterialComposition mc; mc.Set(m, 1); return mc; }
  })");
  ASSERT_FALSE(p.diagnostics.hasErrors()) << p.diagnostics.formatAll();
  ASSERT_TRUE(p.fablet);
  EXPECT_EQ(p.fablet->name, "F");
  EXPECT_EQ(p.fablet->uniforms.size(), 4u);
  EXPECT_EQ(p.fablet->uniforms[3].typeSyntax.arraySizes.size(), 1u);
  EXPECT_EQ(p.fablet->constants.size(), 1u);
  EXPECT_EQ(p.fablet->structs.size(), 1u);
  EXPECT_EQ(p.fablet->functions.size(), 1u);
  EXPECT_EQ(p.fablet->order.size(), 3u);
  ASSERT_TRUE(p.fablet->surface.present);
  EXPECT_EQ(p.fablet->surface.varyings.size(), 3u);
  EXPECT_EQ(p.fablet->surface.varyings[2].direction, ParamDirection::Out);
  ASSERT_TRUE(p.fablet->volume.present);
  EXPECT_TRUE(p.fablet->volume.varyings[1].nearest);
}

TEST(Parser, PrecedenceFollowsGlsl) {
  Parsed p("fablet F { @Volume() { x = a + b * c < d && e; } }");
  ASSERT_FALSE(p.diagnostics.hasErrors()) << p.diagnostics.formatAll();
  const Expr& assign = *p.fablet->volume.body->body[0]->expr;
  ASSERT_EQ(assign.kind, ExprKind::Assign);
  const Expr& andExpr = *assign.args[1];
  EXPECT_EQ(andExpr.op, TokenKind::AmpAmp);
  const Expr& less = *andExpr.args[0];
  EXPECT_EQ(less.op, TokenKind::Less);
  EXPECT_EQ(less.args[0]->op, TokenKind::Plus);
  EXPECT_EQ(less.args[0]->args[1]->op, TokenKind::Star);
}

TEST(Parser, RecoversAndReportsSeveralSyntaxErrors) {
  Parsed p(R"(fablet F {
    @Volume() {
      float x = ;
      x = 1 +;
      return;
    }
  })");
  ASSERT_EQ(p.diagnostics.errors().size(), 2u) << p.diagnostics.formatAll();
  EXPECT_EQ(p.diagnostics.errors()[0].range.begin.line, 3u);
  EXPECT_EQ(p.diagnostics.errors()[0].message, "expected an expression, found ';'");
  EXPECT_EQ(p.diagnostics.errors()[1].range.begin.line, 4u);
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "fablet F { @Volume() { x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + "; } }";
  Parsed p(deep);
  ASSERT_TRUE(p.diagnostics.hasErrors());
  EXPECT_NE(p.diagnostics.errors()[0].message.find("nesting too deep"), std::string::npos);
}

TEST(Parser, LongOperatorAndMemberChainsAreBoundedToo) {
  std::string sum = "1";
  for (int i = 0; i < 100000; ++i) sum += " + 1";
  Parsed chain("fablet F { @Volume() { x = " + sum + "; } }");
  ASSERT_TRUE(chain.diagnostics.hasErrors());
  EXPECT_NE(chain.diagnostics.errors()[0].message.find("nesting too deep"), std::string::npos);
  std::string members = "v";
  for (int i = 0; i < 100000; ++i) members += ".x";
  Parsed postfix("fablet F { @Volume() { x = " + members + "; } }");
  ASSERT_TRUE(postfix.diagnostics.hasErrors());
  EXPECT_NE(postfix.diagnostics.errors()[0].message.find("nesting too deep"), std::string::npos);
  Parsed fine("fablet F { @Volume() { x = 1 + 2 + 3 + 4 + v.x.y[0]; } }");
  EXPECT_FALSE(fine.diagnostics.hasErrors()) << fine.diagnostics.formatAll();
}

TEST(Parser, TextAfterTheFabletIsReported) {
  Parsed p("fablet F { @Volume() { return; } } extra");
  ASSERT_EQ(p.diagnostics.errors().size(), 1u);
  EXPECT_EQ(p.diagnostics.errors()[0].message, "unexpected identifier after the fablet's closing '}'");
  EXPECT_EQ(p.diagnostics.errors()[0].range.begin.column, 36u);
}

}  // namespace
}  // namespace openfab::openfl
