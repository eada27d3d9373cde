// Requirement (core issue, item 9): fixed columns (fields may touch), comma free format, '$'
// comments, case-insensitive names, _TITLE/_ID options, *KEYWORD/*END; malformed numbers are
// reported with file, line and column.
#include <talus/keyword_reader.hpp>

#include <gtest/gtest.h>

namespace {

using talus::DeckLine;
using talus::FieldReader;
using talus::InputError;
using talus::parse_deck_text;

/// One data line of a keyword, with the storage a DeckLine points into.
struct OneLine {
  OneLine(std::string line_text, std::string file_name, int number, std::string keyword)
      : text(std::move(line_text)), file(std::move(file_name)) {
    block.name = std::move(keyword);
    line = DeckLine{text, &file, number};
  }
  std::string text;
  std::string file;
  talus::KeywordBlock block;
  DeckLine line;
};

TEST(KeywordReader, SplitsKeywordsCommentsAndCase) {
  const auto deck = parse_deck_text(
      "*KEYWORD\n"
      "*TITLE\n"
      "a small deck\n"
      "$ a comment\n"
      "*node\n"
      "$#   nid               x\n"
      "       1             0.0             1.0             2.0\n"
      "*COMMENT\n"
      "free text that is not data\n"
      "*ELEMENT_SOLID (ten nodes format)\n"
      "       1       1\n"
      "*END\n"
      "*NODE\n"
      "this is after *END and never read\n",
      "deck.k");
  EXPECT_EQ(deck.title, "a small deck");
  ASSERT_EQ(deck.blocks.size(), 2u);
  EXPECT_EQ(deck.blocks[0].name, "NODE");
  ASSERT_EQ(deck.blocks[0].lines.size(), 1u);
  EXPECT_EQ(deck.blocks[0].lines[0].location().line, 7);
  EXPECT_EQ(deck.blocks[1].name, "ELEMENT_SOLID");
  EXPECT_EQ(deck.blocks[1].suffix, "(ten nodes format)");
}

TEST(KeywordReader, FormatSuffixes) {
  // docs/keywords.md: '%' I10, '+' long, '-' small, after the name or glued to it.
  const auto deck =
      parse_deck_text("*NODE -\n*PART+\n*NODE %\n*ELEMENT_SOLID (ten nodes format)\n", "deck.k");
  ASSERT_EQ(deck.blocks.size(), 4u);
  EXPECT_EQ(deck.blocks[0].format, talus::FieldFormat::standard);
  EXPECT_EQ(deck.blocks[1].name, "PART");
  EXPECT_EQ(deck.blocks[1].format, talus::FieldFormat::long_format);
  EXPECT_EQ(deck.blocks[2].format, talus::FieldFormat::i10);
  EXPECT_EQ(deck.blocks[3].format, talus::FieldFormat::standard) << "prose after the name is no format";
}

TEST(KeywordReader, AKeywordWhoseOnlyCardIsBlankKeepsIt) {
  const auto deck = parse_deck_text("*CONTROL_HOURGLASS\n\n*NODE\n", "deck.k");
  ASSERT_EQ(deck.blocks.size(), 2u);
  ASSERT_EQ(deck.blocks[0].lines.size(), 1u);
  EXPECT_EQ(deck.blocks[0].lines[0].text, "");
}

TEST(KeywordReader, BlankLinesInsideAKeywordAreCardsOfDefaults) {
  const auto deck = parse_deck_text("*PART\n\n         1         1         1\n\n\n*NODE\n", "deck.k");
  ASSERT_EQ(deck.blocks.size(), 2u);
  ASSERT_EQ(deck.blocks[0].lines.size(), 2u) << "the blank heading is kept, trailing blanks are not";
  EXPECT_EQ(deck.blocks[0].lines[0].text, "");
  EXPECT_EQ(deck.blocks[0].lines[1].location().line, 3);
}

TEST(KeywordReader, FixedFieldsMayTouch) {
  // docs/keywords.md: "         17.83000E-6" is MID 1 and RO 7.83e-6 in two 10-wide fields.
  const OneLine one("         17.83000E-6  0.01.000000E8", "deck.k", 3, "MAT_ELASTIC");
  FieldReader fields(one.line, one.block);
  EXPECT_EQ(fields.next_integer(10, 0, "MID"), 1);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 0.0, "RO"), 7.83e-6);
  EXPECT_DOUBLE_EQ(fields.next_real(5, -1.0, "A"), 0.0);
  EXPECT_DOUBLE_EQ(fields.next_real(10, -1.0, "B"), 1.0e8);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 42.0, "C"), 42.0) << "past the end of a short line: the default";
}

TEST(KeywordReader, FreeFormatWithEmptyItems) {
  const OneLine one("1,,0.3, 7.5e-6 ,", "deck.k", 4, "MAT_ELASTIC");
  FieldReader fields(one.line, one.block);
  EXPECT_EQ(fields.next_integer(10, 0, "MID"), 1);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 9.0, "RO"), 9.0);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 0.0, "E"), 0.3);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 0.0, "PR"), 7.5e-6);
  EXPECT_DOUBLE_EQ(fields.next_real(10, 5.0, "DA"), 5.0);
}

TEST(KeywordReader, FortranNumbers) {
  EXPECT_DOUBLE_EQ(*talus::parse_real("1.E20"), 1e20);
  EXPECT_DOUBLE_EQ(*talus::parse_real("1.00000E20"), 1e20);
  EXPECT_DOUBLE_EQ(*talus::parse_real("2.5D-3"), 2.5e-3);
  EXPECT_DOUBLE_EQ(*talus::parse_real("1.5-3"), 1.5e-3);
  EXPECT_DOUBLE_EQ(*talus::parse_real("-7"), -7.0);
  EXPECT_FALSE(talus::parse_real("1.2.3"));
  EXPECT_FALSE(talus::parse_real("abc"));
  EXPECT_FALSE(talus::parse_real("0x10"));
  EXPECT_FALSE(talus::parse_real("nan"));
  EXPECT_EQ(*talus::parse_integer("12"), 12);
  EXPECT_EQ(*talus::parse_integer("3."), 3);
  EXPECT_FALSE(talus::parse_integer("3.5"));
}

TEST(KeywordReader, MalformedNumberNamesFileLineColumnAndField) {
  const OneLine one("         1   1.0x-6", "model/materials.k", 12, "MAT_ELASTIC");
  FieldReader fields(one.line, one.block);
  fields.next_integer(10, 0, "MID");
  try {
    fields.next_real(10, 0.0, "RO");
    FAIL() << "a malformed number was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("model/materials.k:12:11"), std::string::npos) << message;
    EXPECT_NE(message.find("RO"), std::string::npos) << message;
    EXPECT_NE(message.find("1.0x-6"), std::string::npos) << message;
  }
}

TEST(KeywordReader, KeywordOptions) {
  auto name = talus::split_keyword_options("SET_NODE_LIST_TITLE");
  EXPECT_EQ(name.base, "SET_NODE_LIST");
  EXPECT_TRUE(name.title);
  name = talus::split_keyword_options("BOUNDARY_PRESCRIBED_MOTION_SET_ID");
  EXPECT_EQ(name.base, "BOUNDARY_PRESCRIBED_MOTION_SET");
  EXPECT_TRUE(name.id);
  EXPECT_FALSE(name.title);
  name = talus::split_keyword_options("MAT_ELASTIC");
  EXPECT_EQ(name.base, "MAT_ELASTIC");
  EXPECT_FALSE(name.title || name.id);
}

TEST(KeywordReader, DataBeforeAnyKeywordIsAnError) {
  EXPECT_THROW(parse_deck_text("1, 2, 3\n*NODE\n", "deck.k"), InputError);
}

TEST(KeywordReader, MissingFileIsNamed) {
  try {
    talus::read_deck_file("no/such/deck.k");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no/such/deck.k: no such file"), std::string::npos)
        << error.what();
  }
}

}  // namespace
