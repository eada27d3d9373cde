// Cross sections (*DATABASE_CROSS_SECTION_PLANE and _SET); the solid element sets they name
// (*SET_SOLID) are read in element_set_cards.cpp. What a section measures is defined in
// core/src/sensors/cross_sections.hpp; the sets a card names are resolved when the run starts, since they may
// stand anywhere in the deck.
#include "card_readers.hpp"

#include <algorithm>
#include <cmath>

namespace talus::cards {
namespace {

/// The section id: from the _ID card (CSID A10, TITLE A70), else the place in the deck.
int64_t read_section_id(const KeywordBlock& block, const KeywordName& name, Model& model, std::string& title,
                        size_t& start) {
  start = 0;
  int64_t id = static_cast<int64_t>(model.cross_sections.size()) + 1;
  if (name.id) {
    require_lines(block, 1, "an ID card CSID HEADING first");
    FieldReader fields(block.lines[0], block);
    id = fields.next_id(10, IdFamily::other, "CSID");
    if (id <= 0) throw InputError(fields.last_location(), "*" + block.name + ": CSID must be positive");
    std::string_view rest = block.lines[0].text;
    const size_t width = static_cast<size_t>(block.format == FieldFormat::long_format ? 20 : 10);
    if (!fields.free_format() && rest.size() > width) {
      DeckLine heading = block.lines[0];
      heading.text = rest.substr(width);
      title = leading_text(heading, block.format == FieldFormat::long_format ? 160 : 70);
      title.erase(0, std::min(title.size(), title.find_first_not_of(" \t")));
    }
    start = 1;
  }
  for (const CrossSectionDefinition& other : model.cross_sections)
    if (other.id == id)
      throw InputError(block.location, "*" + block.name + ": cross section " + std::to_string(id) +
                                           " is defined twice (the first at " + other.location.to_string() +
                                           ")");
  return id;
}

/// Card 2's ID names a rigid body, accelerometer or coordinate system whose local frame the
/// resultants would be written in: only the global frame is written today.
void require_global_frame(FieldReader& fields, const KeywordBlock& block) {
  const int64_t frame = fields.next_integer(10, 0, "ID");
  const SourceLocation where = fields.last_location();
  const int64_t type = fields.next_integer(10, 0, "ITYPE");
  if (frame != 0)
    throw InputError(where, "*" + block.name + ": ID " + std::to_string(frame) + " (ITYPE " +
                                std::to_string(type) +
                                ") asks for resultants in a local frame; only the global frame is "
                                "supported yet (give ID 0)");
}

void read_cross_section_plane(const KeywordBlock& block, const KeywordName& name, Model& model) {
  require_unscaled(block, "a cross-section plane's coordinates");
  CrossSectionDefinition section;
  size_t start = 0;
  section.id = read_section_id(block, name, model, section.title, start);
  require_lines(block, start + 1, "a card PSID XCT YCT ZCT XCH YCH ZCH RADIUS");
  FieldReader first(block.lines[start], block);
  section.is_plane = true;
  section.part_set_id = first.next_id(10, IdFamily::set, "PSID");
  section.location = first.last_location();
  const char* tail_names[3] = {"XCT", "YCT", "ZCT"};
  const char* head_names[3] = {"XCH", "YCH", "ZCH"};
  const char* edge_names[3] = {"XHEV", "YHEV", "ZHEV"};
  for (size_t i = 0; i < 3; ++i) section.tail[i] = first.next_real(10, 0.0, tail_names[i]);
  for (size_t i = 0; i < 3; ++i) section.head[i] = first.next_real(10, 0.0, head_names[i]);
  section.radius = first.next_real(10, 0.0, "RADIUS");
  if (section.radius < 0.0)
    throw InputError(first.last_location(),
                     "*" + block.name +
                         ": a negative RADIUS (centre and normal given by node ids) is "
                         "not supported yet; give coordinates and RADIUS > 0");
  double normal_length = 0.0;
  for (size_t i = 0; i < 3; ++i) normal_length += std::pow(section.head[i] - section.tail[i], 2);
  if (!(normal_length > 0.0))
    throw InputError(section.location, "*" + block.name +
                                           ": the normal's tail (XCT, YCT, ZCT) and head (XCH, "
                                           "YCH, ZCH) are the same point");
  if (block.lines.size() > start + 1) {
    FieldReader second(block.lines[start + 1], block);
    for (size_t i = 0; i < 3; ++i) section.edge_head[i] = second.next_real(10, 0.0, edge_names[i]);
    section.length_l = second.next_real(10, 0.0, "LENL");
    section.length_m = second.next_real(10, 0.0, "LENM");
    if (section.length_l < 0.0 || section.length_m < 0.0)
      throw InputError(second.last_location(), "*" + block.name + ": LENL and LENM must not be negative");
    require_global_frame(second, block);
  }
  model.cross_sections.push_back(section);
}

void read_cross_section_set(const KeywordBlock& block, const KeywordName& name, Model& model) {
  CrossSectionDefinition section;
  size_t start = 0;
  section.id = read_section_id(block, name, model, section.title, start);
  require_lines(block, start + 1, "a card NSID HSID BSID SSID TSID DSID ID ITYPE");
  FieldReader fields(block.lines[start], block);
  section.is_plane = false;
  section.node_set_id = fields.next_id(10, IdFamily::set, "NSID");
  section.location = fields.last_location();
  if (section.node_set_id <= 0)
    throw InputError(section.location, "*" + block.name + ": NSID (the section's nodes) is required");
  section.solid_set_id = fields.next_id(10, IdFamily::set, "HSID");
  const SourceLocation solid_location = fields.last_location();
  for (const char* other : {"BSID", "SSID", "TSID", "DSID"})
    if (fields.next_id(10, IdFamily::set, other) != 0)
      throw InputError(fields.last_location(), "*" + block.name + ": " + other +
                                                   " names beam, shell, thick shell or discrete elements; "
                                                   "only solid element sets (HSID) are supported yet");
  if (section.solid_set_id <= 0)
    throw InputError(solid_location, "*" + block.name + ": HSID (the solid elements cut) is required");
  require_global_frame(fields, block);
  model.cross_sections.push_back(section);
}

}  // namespace

void add_cross_section_cards(HandlerTable& table) {
  table["DATABASE_CROSS_SECTION_PLANE"] = {read_cross_section_plane, false, true};
  table["DATABASE_CROSS_SECTION_SET"] = {read_cross_section_set, false, true};
}

}  // namespace talus::cards
