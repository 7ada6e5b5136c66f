#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/io/input/detail/expression.hpp>
#include <string>

namespace pkmfe::detail {
namespace {

double eval(const std::string& s, const Variables& v = {}) { return evaluate_expression(s, v); }

/// The reason evaluate_expression gives for `s` (fails the test when there is none).
std::string reason(const std::string& s, const Variables& v = {}) {
  try {
    const double x = evaluate_expression(s, v);
    ADD_FAILURE() << "'" << s << "' evaluated to " << x;
  } catch (const ExpressionError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpressionTest, OperatorsAndPrecedence) {
  EXPECT_EQ(eval("1+2*3"), 7.0);
  EXPECT_EQ(eval("(1+2)*3"), 9.0);
  EXPECT_EQ(eval("7/2"), 3.5);
  EXPECT_EQ(eval("2^10"), 1024.0);
  EXPECT_EQ(eval("2^3^2"), 512.0);  // right-associative: 2^(3^2)
  EXPECT_EQ(eval("-2^2"), -4.0);    // the power binds tighter than the unary minus
  EXPECT_EQ(eval("2*-3"), -6.0);
  EXPECT_EQ(eval("1.5e3 - 1e-3"), 1499.999);
  EXPECT_EQ(eval(" 2 * ( 3 + 4 ) "), 14.0);
}

TEST(ExpressionTest, ConstantsAndFunctions) {
  EXPECT_DOUBLE_EQ(eval("pi"), std::acos(-1.0));
  EXPECT_DOUBLE_EQ(eval("180*deg"), std::acos(-1.0));
  EXPECT_DOUBLE_EQ(eval("sqrt(2)"), std::sqrt(2.0));
  EXPECT_EQ(eval("abs(-3.5)"), 3.5);
  EXPECT_DOUBLE_EQ(eval("sin(30*deg)"), 0.5);
  EXPECT_DOUBLE_EQ(eval("cos(60*deg)"), 0.5);
  EXPECT_DOUBLE_EQ(eval("tan(45*deg)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("asin(0.5)"), std::asin(0.5));
  EXPECT_DOUBLE_EQ(eval("acos(0.5)"), std::acos(0.5));
  EXPECT_DOUBLE_EQ(eval("atan(1)"), std::atan(1.0));
  EXPECT_DOUBLE_EQ(eval("atan2(1, -1)"), 0.75 * std::acos(-1.0));  // the quadrant
  EXPECT_DOUBLE_EQ(eval("exp(1)"), std::exp(1.0));
  EXPECT_DOUBLE_EQ(eval("log(exp(2))"), 2.0);  // natural logarithm
  EXPECT_DOUBLE_EQ(eval("log(100)"), std::log(100.0));
  EXPECT_EQ(eval("min(3, -1, 2)"), -1.0);
  EXPECT_EQ(eval("max(3, -1, 2)"), 3.0);
  EXPECT_EQ(eval("max(4)"), 4.0);
}

TEST(ExpressionTest, Variables) {
  const Variables v{{"L", 1.2}, {"h_2", 0.01}};
  EXPECT_DOUBLE_EQ(eval("L*2 + h_2", v), 2.41);
  EXPECT_EQ(expression_names("L*2 + h_2 + L + sin(x)"),
            (std::vector<std::string>{"L", "h_2", "x"}));
  EXPECT_TRUE(expression_names("2*pi + sqrt(2)").empty());
}

TEST(ExpressionTest, MuparserExtrasAreRefused) {
  // Only the documented vocabulary: muparser's own constants, functions and operators are not
  // part of it.
  EXPECT_NE(reason("_pi").find("unknown name '_pi' (did you mean 'pi'?)"), std::string::npos);
  EXPECT_NE(reason("_e").find("unknown name '_e'"), std::string::npos);
  EXPECT_NE(reason("ln(2)").find("unknown function 'ln' (log is the natural logarithm)"),
            std::string::npos);
  EXPECT_NE(reason("sum(1, 2)").find("unknown function 'sum'"), std::string::npos);
  EXPECT_NE(reason("log10(2)").find("unknown function 'log10'"), std::string::npos);
  EXPECT_NE(reason("1 ? 2 : 3").find("'?' is not part of the expression language"),
            std::string::npos);
  EXPECT_NE(reason("1 < 2").find("'<' is not part"), std::string::npos);
  EXPECT_NE(reason("1 == 1").find("'=' is not part"), std::string::npos);
  EXPECT_NE(reason("1 && 1").find("'&' is not part"), std::string::npos);
  EXPECT_NE(reason("x = 3").find("'=' is not part"), std::string::npos);
  EXPECT_NE(reason("\"a\"").find("'\"' is not part"), std::string::npos);
  EXPECT_NE(reason("1, 2").find("more than one value"), std::string::npos);
}

TEST(ExpressionTest, Errors) {
  EXPECT_NE(reason("L*2+", {{"L", 1.0}}).find("Unexpected end of expression"), std::string::npos);
  // muparser calls a trailing operator an "Internal error": the message says what is wrong.
  for (const char* s : {"L*+", "+", "2*-"}) {
    const std::string r = reason(s, {{"L", 1.0}});
    EXPECT_NE(r.find("Unexpected end of expression"), std::string::npos) << s << ": " << r;
    EXPECT_EQ(r.find("Internal"), std::string::npos) << s << ": " << r;
  }
  EXPECT_NE(reason("(1+2").find("parenthes"), std::string::npos);
  EXPECT_NE(reason("3 2").find("Unexpected value"), std::string::npos);
  EXPECT_NE(reason("Lx*2", {{"L", 1.0}, {"h", 2.0}}).find("unknown name 'Lx' (did you mean 'L'?)"),
            std::string::npos);
  for (const char* s : {"1/0", "sqrt(-1)", "log(0)", "asin(2)", "10^400"})
    EXPECT_NE(reason(s).find("not finite"), std::string::npos) << s;
  try {
    eval("foo + 1");
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.kind(), ExpressionError::Kind::unknown_name);
    EXPECT_EQ(e.name(), "foo");
  }
}

TEST(ExpressionTest, Identifiers) {
  EXPECT_TRUE(is_identifier("L"));
  EXPECT_TRUE(is_identifier("_a1"));
  EXPECT_FALSE(is_identifier("1a"));
  EXPECT_FALSE(is_identifier("a-b"));
  EXPECT_FALSE(is_identifier(""));
}

}  // namespace
}  // namespace pkmfe::detail
