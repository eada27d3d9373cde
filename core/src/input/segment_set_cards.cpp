// *SET_SEGMENT (and _TITLE): a list of surface segments for contact (Keyword User's Manual,
// volume I, *SET_SEGMENT):
//   card 1  SID DA1 DA2 DA3 DA4 SOLVER
//   then    N1 N2 N3 N4 A1 A2 A3 A4    one segment per card; N4 = N3 (or blank) is a triangle
// The segment's node order gives its orientation (counter-clockwise seen from where the contact
// comes), except on a face of one solid element, which the contact side turns to face out of
// its element whatever the listed order (core/src/contact/segment_orientation.hpp). The attributes DA1-DA4
// and A1-A4 are read and left: no Talus contact uses them.
#include "card_readers.hpp"

namespace talus::cards {
namespace {

void read_set_segment(const KeywordBlock& block, const KeywordName& name, Model& model) {
  SegmentSet set;
  const size_t start = first_card(block, name, &set.title);
  require_lines(block, start + 1, "a card SID DA1 DA2 DA3 DA4 SOLVER");
  FieldReader head(block.lines[start], block);
  set.id = head.next_id(10, IdFamily::set, "SID");
  set.location = head.last_location();
  if (set.id <= 0) throw InputError(set.location, "*SET_SEGMENT: SID must be positive");
  for (size_t k = start + 1; k < block.lines.size(); ++k) {
    if (is_blank(block.lines[k])) continue;
    FieldReader fields(block.lines[k], block);
    std::array<int64_t, 4> nodes{};
    const char* names[4] = {"N1", "N2", "N3", "N4"};
    for (size_t a = 0; a < 4; ++a) nodes[a] = fields.next_id(10, IdFamily::node, names[a]);
    if (nodes[3] == 0) nodes[3] = nodes[2];
    for (size_t a = 0; a < 3; ++a)
      if (nodes[a] <= 0)
        throw InputError(block.lines[k].location(), "*SET_SEGMENT " + std::to_string(set.id) + ": " +
                                                        names[a] +
                                                        " is missing (a segment has 3 or 4 nodes)");
    set.segments.push_back(nodes);
  }
  if (set.segments.empty())
    throw InputError(set.location, "*SET_SEGMENT " + std::to_string(set.id) + " has no segments");
  if (model.segment_sets.count(set.id))
    throw InputError(set.location, "segment set " + std::to_string(set.id) + " is defined twice (first at " +
                                       model.segment_sets.at(set.id).location.to_string() + ")");
  model.segment_sets[set.id] = set;
}

}  // namespace

void add_segment_set_cards(HandlerTable& table) {
  table["SET_SEGMENT"] = {read_set_segment, true, false};
}

}  // namespace talus::cards
