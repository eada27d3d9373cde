// Requirement (decks issue, item 2, and the quirks of docs/keywords.md): unsupported keywords that
// change the physics stop the build with the list of all of them unless allowed; output requests
// warn once; a skipped material or section leaves out a part without solids and refuses one with
// solids; the SOLVER field glued to blank fields ("0.0MECH") of set cards is read past.
#include "test_support.hpp"

#include <talus/deck_builder.hpp>

#include <gtest/gtest.h>

namespace {

using namespace talus::testing;

std::string base_deck(const std::string& extra) {
  BoxMesh mesh;
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.001"}) + mesh.cards() +
         elastic_part_cards(1e-6, 0.2, 0.3) + extra + "*END\n";
}

class DeckUnsupported : public ::testing::Test {
 protected:
  std::unique_ptr<talus::PluginRegistry> registry = builtin_registry();

  talus::Model build(const std::string& text, bool allow) {
    talus::BuildOptions options;
    options.allow_unsupported = allow;
    return talus::build_model(talus::parse_deck_text(text, "deck.k"), *registry, "deck.k", options);
  }
  std::string error_of(const std::string& text, bool allow) {
    try {
      build(text, allow);
    } catch (const talus::InputError& error) {
      return error.what();
    }
    return "";
  }
};

TEST_F(DeckUnsupported, PhysicsKeywordsStopTheBuildAllListed) {
  const std::string contact = "*CONTACT_ERODING_SINGLE_SURFACE\n" + card({"0", "0", "5"});
  const std::string text = base_deck(contact + "*RIGIDWALL_GEOMETRIC_FLAT\n" + card({"0"}) + contact);
  const std::string message = error_of(text, false);
  EXPECT_EQ(message.rfind("deck.k:", 0), 0u) << message;
  EXPECT_NE(message.find("unsupported keyword *CONTACT_ERODING_SINGLE_SURFACE and 1 more"), std::string::npos)
      << message;
  EXPECT_NE(message.find("*CONTACT_ERODING_SINGLE_SURFACE: 2 time(s), first at deck.k:"), std::string::npos)
      << message;
  EXPECT_NE(message.find("*RIGIDWALL_GEOMETRIC_FLAT: 1 time(s)"), std::string::npos) << message;
  EXPECT_NE(message.find("--allow-unsupported"), std::string::npos) << message;

  const talus::Model model = build(text, true);
  ASSERT_EQ(model.input.unsupported.size(), 2u);
  EXPECT_EQ(model.input.unsupported[0].keyword, "*CONTACT_ERODING_SINGLE_SURFACE");
  EXPECT_EQ(model.input.unsupported[0].count, 2u);
  EXPECT_TRUE(model.input.unsupported[0].changes_physics);
  EXPECT_TRUE(model.input.has_unsupported_physics());
  EXPECT_EQ(model.solids.size(), 1u) << "what can be read is still read";
}

TEST_F(DeckUnsupported, OutputRequestsWarnOnceAndDoNotStop) {
  const std::string request = "*DATABASE_MATSUM\n" + card({"0.1"});
  const talus::Model model = build(base_deck(request + request + request), false);
  ASSERT_EQ(model.input.unsupported.size(), 1u);
  EXPECT_FALSE(model.input.unsupported[0].changes_physics);
  EXPECT_EQ(model.input.unsupported[0].count, 3u);
  size_t warnings = 0;
  for (const std::string& warning : model.input.warnings)
    warnings += warning.find("*DATABASE_MATSUM") != std::string::npos;
  EXPECT_EQ(warnings, 1u) << "one warning for three requests";
}

TEST_F(DeckUnsupported, SkippedMaterialLeavesOutAnEmptyPartButRefusesOneWithSolids) {
  // *MAT_SOIL_AND_FOAM (005): a material no plugin answers to.
  const std::string unsupported =
      "*MAT_SOIL_AND_FOAM\n" + card({"5", "1e-6", "0.01", "0.1"}) + card({"0"}) + card({"0"});
  const std::string empty_part = "*PART\nsupport\n" + card({"5", "1", "5"});
  const talus::Model model = build(base_deck(unsupported + empty_part), true);
  EXPECT_EQ(model.parts.count(5), 0u);
  ASSERT_EQ(model.input.skipped_parts.size(), 1u);
  EXPECT_NE(model.input.skipped_parts[0].reason.find("material 5 is a *MAT_SOIL_AND_FOAM card"),
            std::string::npos);
  // The same material on the part that holds the solid: refused, naming the part and the card.
  BoxMesh mesh;
  const std::string with_solids = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.001"}) + mesh.cards() +
                                  "*PART\nsolid part\n" + card({"1", "1", "5"}) + "*SECTION_SOLID\n" +
                                  card({"1", "1"}) + unsupported + "*END\n";
  const std::string message = error_of(with_solids, true);
  EXPECT_NE(message.find("part 1: material 5 is a *MAT_SOIL_AND_FOAM card, which is not supported"),
            std::string::npos)
      << message;
}

TEST_F(DeckUnsupported, SolverFieldGluedToBlankFieldsIsReadPast) {
  // a quirk of real decks (docs/keywords.md): "0.0MECH" — SOLVER written right after the blank DA4 field.
  const talus::Model model = build(
      base_deck(
          "*SET_NODE_LIST\n         7       0.0       0.0       0.0       0.0MECH\n         1         2\n"),
      false);
  ASSERT_EQ(model.node_sets.count(7), 1u);
  EXPECT_EQ(model.node_sets.at(7).node_ids, (std::vector<int64_t>{1, 2}));
}

}  // namespace
