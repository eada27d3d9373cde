// Requirement (decks issue, item 1): *PARAMETER, *PARAMETER_EXPRESSION (arithmetic with the
// usual functions), *PARAMETER_LOCAL, &name and -&name in any field, across include levels;
// *PARAMETER_DUPLICATION; overrides of a parameter by a study or the command line.
#include "test_support.hpp"

#include <talus/deck_builder.hpp>
#include <talus/expression.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace talus::testing;

double evaluate(const std::string& text) {
  return talus::evaluate_expression(text, [](std::string_view name) -> std::optional<double> {
    if (name == "SEX") return 1.0;
    if (name == "L") return 420.0;
    return std::nullopt;
  });
}

TEST(Expression, ArithmeticPrecedenceAndFunctions) {
  EXPECT_DOUBLE_EQ(evaluate("0.4182+SEX*0.0703"), 0.4885);  // the form of docs/keywords.md's example
  EXPECT_DOUBLE_EQ(evaluate("2+3*4"), 14.0);
  EXPECT_DOUBLE_EQ(evaluate("(2+3)*4"), 20.0);
  EXPECT_DOUBLE_EQ(evaluate("2**3**2"), 512.0) << "** is right-associative";
  EXPECT_DOUBLE_EQ(evaluate("-2**2"), -4.0) << "** binds tighter than unary minus, as in Fortran";
  EXPECT_DOUBLE_EQ(evaluate("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(evaluate("&L/2 - 1.5D1"), 195.0);
  EXPECT_DOUBLE_EQ(evaluate("sqrt(16)+abs(-2)+max(1,7,3)+min(4,2)"), 4.0 + 2.0 + 7.0 + 2.0);
  EXPECT_NEAR(evaluate("sin(atan2(1,1))**2"), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(evaluate("mod(7,3)+int(2.7)+nint(2.5)+sign(3,-1)"), 1.0 + 2.0 + 3.0 - 3.0);
  EXPECT_NEAR(evaluate("exp(log(10))+log10(1000)"), 13.0, 1e-12);
}

TEST(Expression, ErrorsSayWhereAndWhy) {
  const std::pair<const char*, const char*> cases[] = {
      {"1+", "ends where a value"}, {"2*(3", "missing ')'"},     {"4/0", "division by zero"},
      {"sqrt(-1)", "not finite"},   {"nosuch+1", "not defined"}, {"frob(2)", "unknown function"},
      {"1 2", "unexpected '2'"},    {"atan2(1)", "takes 2"}};
  for (const auto& [text, reason] : cases) {
    try {
      evaluate(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const talus::ExpressionError& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << text << ": " << error.what();
    }
  }
  std::string deep(500, '(');
  EXPECT_THROW(evaluate(deep + "1" + std::string(500, ')')), talus::ExpressionError) << "bounded nesting";
}

class DeckParameters : public ::testing::Test {
 protected:
  TemporaryFolder folder{"parameters"};
  std::unique_ptr<talus::PluginRegistry> registry = builtin_registry();

  talus::Model read(const std::filesystem::path& path, const talus::ReadOptions& options = {}) {
    return talus::build_model(talus::read_deck_file(path, options), *registry, path.string());
  }
  std::string error_of(const std::filesystem::path& path, const talus::ReadOptions& options = {}) {
    try {
      read(path, options);
    } catch (const talus::InputError& error) {
      return error.what();
    }
    return "";
  }
  static double youngs_modulus(const talus::Model& model, int64_t material) {
    const talus::MaterialDefinition& definition = model.materials.at(material);
    return definition.props[static_cast<size_t>(definition.parameter_index("E"))];
  }

  /// A deck whose material 1 reads E and RO from parameters, with a nested include.
  void write_model(const std::string& main_parameters, const std::string& child_text) {
    BoxMesh mesh;
    write_text(folder / "sub/child.k", child_text);
    write_text(folder / "sub/level1.k", "*PARAMETER_LOCAL\nR hidden       5.0\n*INCLUDE\nchild.k\n");
    write_text(folder / "main.k", "*KEYWORD\n" + main_parameters + "*INCLUDE\nsub/level1.k\n" + mesh.cards() +
                                      "*PART\nblock\n" + card({"1", "1", "1"}) + "*SECTION_SOLID\n" +
                                      card({"1", "1"}) +
                                      "*MAT_ELASTIC\n         1&rho      &youngs        0.3\n"
                                      "*CONTROL_TERMINATION\n" +
                                      card({"&end_time"}) + "*END\n");
  }
  void SetUp() override { std::filesystem::create_directories(folder / "sub"); }
};

TEST_F(DeckParameters, ValuesAndExpressionsAcrossIncludeLevels) {
  // Left-justified (&rho) and right-justified (   &youngs) references; an expression two
  // include levels down that uses a global of the main file and a local of its parent.
  write_model("*PARAMETER\nR rho     7.85e-6   Rscale         2.0\nR end_time     0.001\n",
              "*PARAMETER_EXPRESSION\nR youngs    0.105*scale*hidden/5.0\n");
  const talus::Model model = read(folder / "main.k");
  EXPECT_DOUBLE_EQ(youngs_modulus(model, 1), 0.21);
  EXPECT_DOUBLE_EQ(model.materials.at(1).density(), 7.85e-6);
  EXPECT_DOUBLE_EQ(model.controls.end_time, 0.001);
  EXPECT_EQ(model.input.parameters, 4u) << "rho, scale, end_time and youngs are global; hidden is local";
}

TEST_F(DeckParameters, NegatedReferenceAndIntegerParameters) {
  write_text(folder / "main.k",
             "*KEYWORD\n*PARAMETER\nR x0            -2.5I nid              7\n*NODE\n"
             "   &nid           -&x0             1.0             2.0\n"
             "*END\n");
  const talus::Deck deck = talus::read_deck_file(folder / "main.k");
  ASSERT_EQ(deck.blocks.size(), 1u);
  talus::FieldReader fields(deck.blocks[0].lines[0], deck.blocks[0]);
  EXPECT_EQ(fields.next_integer(8, 0, "NID"), 7);
  EXPECT_DOUBLE_EQ(fields.next_real(16, 0.0, "X"), 2.5);
}

TEST_F(DeckParameters, LocalParametersStayInTheirFile) {
  // `hidden` is local to level1.k and visible in its child; the main file cannot see it.
  write_model("*PARAMETER\nR rho     7.85e-6   R youngs      0.21\nR end_time   &hidden\n", "");
  const std::string message = error_of(folder / "main.k");
  EXPECT_NE(message.find("main.k:4:11: parameter 'hidden' is not defined"), std::string::npos) << message;
}

TEST_F(DeckParameters, ExpressionErrorsNameTheColumn) {
  write_model("*PARAMETER\nR rho     7.85e-6   Rend_time     0.001\n",
              "*PARAMETER_EXPRESSION\nR youngs    0.105*(scale\n");
  const std::string message = error_of(folder / "main.k");
  EXPECT_NE(message.find("child.k:2:20: *PARAMETER_EXPRESSION youngs: parameter 'scale' is not defined"),
            std::string::npos)
      << message;
}

TEST_F(DeckParameters, DuplicatesFollowTheDuplicationPolicy) {
  const std::string twice =
      "*PARAMETER\nR rho     7.85e-6   R youngs      0.21\nR end_time     0.001\n"
      "*PARAMETER\nR youngs      0.42\n";
  write_model(twice, "");
  talus::Deck deck = talus::read_deck_file(folder / "main.k");
  EXPECT_DOUBLE_EQ(youngs_modulus(talus::build_model(deck, *registry, "main.k"), 1), 0.21)
      << "LS-DYNA's default (DFLAG 1) keeps the first definition";
  ASSERT_FALSE(deck.warnings.empty());
  EXPECT_NE(deck.warnings.front().find("main.k:6:1: *PARAMETER: parameter 'youngs' is defined again"),
            std::string::npos)
      << deck.warnings.front();
  write_model("*PARAMETER_DUPLICATION\n         2\n" + twice, "");
  EXPECT_DOUBLE_EQ(youngs_modulus(read(folder / "main.k"), 1), 0.42) << "DFLAG 2 takes the new value";
  write_model("*PARAMETER_DUPLICATION\n         3\n" + twice, "");
  EXPECT_NE(error_of(folder / "main.k").find("defined again"), std::string::npos) << "DFLAG 3 is an error";
}

TEST_F(DeckParameters, OverridesReplaceTheDecksValue) {
  write_model("*PARAMETER\nR rho     7.85e-6   R youngs      0.21\nR end_time     0.001\n", "");
  talus::ReadOptions options;
  options.parameter_overrides["youngs"] = "0.07";
  EXPECT_DOUBLE_EQ(youngs_modulus(read(folder / "main.k", options), 1), 0.07);
  options.parameter_overrides["no_such_name"] = "1";
  EXPECT_NE(error_of(folder / "main.k", options).find("parameter override 'no_such_name'"),
            std::string::npos);
}

TEST_F(DeckParameters, ExpressionsWithCommasInADeck) {
  // Two-argument functions put commas in the A70 expression field of a fixed-format line; a
  // comma inside the name field makes the name free format instead.
  write_text(folder / "main.k",
             "*KEYWORD\n*PARAMETER_EXPRESSION\nR e       max(0.1,0.2)+atan2(0,1)\n"
             "Rf,min(2,3)*mod(7,4)\n*END\n");
  const talus::Deck deck = talus::read_deck_file(folder / "main.k");
  ASSERT_NE(deck.global_parameters().find("e"), nullptr);
  EXPECT_DOUBLE_EQ(deck.global_parameters().find("e")->number, 0.2);
  ASSERT_NE(deck.global_parameters().find("f"), nullptr);
  EXPECT_DOUBLE_EQ(deck.global_parameters().find("f")->number, 6.0);
}

TEST_F(DeckParameters, OverflowIsRefusedAtTheExpression) {
  write_text(folder / "main.k",
             "*KEYWORD\n*PARAMETER\nR big        1e300\n*PARAMETER_EXPRESSION\n"
             "R e       big*big\n*END\n");
  const std::string message = error_of(folder / "main.k");
  EXPECT_NE(message.find("main.k:5:14: *PARAMETER_EXPRESSION e: product is not finite"), std::string::npos)
      << message;
}

TEST_F(DeckParameters, ARedefinedParameterIsSeenInReadingOrder) {
  // With DFLAG 2 the new value is taken from where it is defined on: a reference and an
  // expression between the two definitions both see the first value, a later one the second.
  write_model(
      "*PARAMETER_DUPLICATION\n         2\n*PARAMETER\nR rho     7.85e-6   R end_time     0.001\n"
      "R youngs        0.3\n",
      "*PARAMETER_EXPRESSION\nR copy      youngs*1.0\n*PARAMETER\nR youngs        0.2\n");
  // child.k is read inside level1.k, which main.k includes before its *MAT_ELASTIC: the card's
  // &youngs comes after the second definition.
  const talus::Deck deck = talus::read_deck_file(folder / "main.k");
  EXPECT_DOUBLE_EQ(deck.global_parameters().find("copy")->number, 0.3) << "evaluated before the redefinition";
  EXPECT_DOUBLE_EQ(youngs_modulus(talus::build_model(deck, *registry, "main.k"), 1), 0.2);
  // A reference before the redefinition sees the first value.
  write_text(folder / "early.k",
             "*KEYWORD\n*PARAMETER_DUPLICATION\n         2\n*PARAMETER\nR x            1.5\n"
             "*NODE\n       1            &x             0.0             0.0\n*PARAMETER\n"
             "R x            2.5\n*NODE\n       2            &x             0.0             0.0\n"
             "*END\n");
  const talus::Deck early = talus::read_deck_file(folder / "early.k");
  ASSERT_EQ(early.blocks.size(), 2u);
  talus::FieldReader first(early.blocks[0].lines[0], early.blocks[0]);
  first.skip(8);
  EXPECT_DOUBLE_EQ(first.next_real(16, 0.0, "X"), 1.5);
  talus::FieldReader second(early.blocks[1].lines[0], early.blocks[1]);
  second.skip(8);
  EXPECT_DOUBLE_EQ(second.next_real(16, 0.0, "X"), 2.5);
}

TEST_F(DeckParameters, FreeFormatParameters) {
  // docs/keywords.md: "rtbumper,2.9785,rtrailb,..." — type letter and name in one item.
  write_text(folder / "main.k", "*KEYWORD\n*PARAMETER\nrtbumper,2.9785,itimes,3\n*END\n");
  const talus::Deck deck = talus::read_deck_file(folder / "main.k");
  const talus::DeckParameter* bumper = deck.global_parameters().find("tbumper");
  ASSERT_NE(bumper, nullptr);
  EXPECT_DOUBLE_EQ(bumper->number, 2.9785);
  ASSERT_NE(deck.global_parameters().find("times"), nullptr);
  EXPECT_EQ(deck.global_parameters().find("times")->type, 'I');
}

}  // namespace
