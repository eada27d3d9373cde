// Element sets, one reader for both (Keyword User's Manual, volume I, *SET_SHELL, *SET_SOLID):
// *SET_SOLID (and _TITLE): solid element ids, the cuts of *DATABASE_CROSS_SECTION_SET and the
// element sensors' sets. *SET_SHELL and *SET_SHELL_LIST (and _TITLE): shell element sets, the
// sides of contact cards with SSTYP/MSTYP 1:
//   card 1  SID DA1 DA2 DA3 DA4 SOLVER   only SID is used (the attributes name no Talus property)
//   then    K1 ... K8                    eight shell element ids (I10) per line, blank or 0 skipped,
//                                        negative refused; SID must be positive
// The ids are those of *ELEMENT_SHELL, shifted as the block's *INCLUDE_TRANSFORM shifts element
// ids (as *SET_SOLID's are). What they name is checked where a set is used (a contact side:
// core/src/contact/contact_surfaces.cpp), since the elements may come later in the deck.
#include "card_readers.hpp"

#include <map>
#include <string>

namespace talus::cards {
namespace {

/// An element set: card 1 (`first_card_fields`, "a card SID ...", for the message when it is missing), then 8
/// element ids (I10) per line, into `sets` (`family`: "shell", "solid", for the messages).
void read_element_set(const KeywordBlock& block, const KeywordName& name, std::map<int64_t, ElementSet>& sets,
                      const char* family, const char* first_card_fields) {
  ElementSet set;
  const size_t start = first_card(block, name, &set.title);
  require_lines(block, start + 1, first_card_fields);
  FieldReader head(block.lines[start], block);
  set.id = head.next_id(10, IdFamily::set, "SID");
  set.location = head.last_location();
  if (set.id <= 0) throw InputError(set.location, "*" + block.name + ": SID must be positive");
  for (size_t k = start + 1; k < block.lines.size(); ++k) {
    if (is_blank(block.lines[k])) continue;
    FieldReader fields(block.lines[k], block);
    for (int item = 0; item < 8; ++item) {
      const int64_t id = fields.next_integer(10, 0, "K");
      if (id < 0)
        throw InputError(fields.last_location(), "*" + block.name + " " + std::to_string(set.id) +
                                                     ": element id " + std::to_string(id) + " is negative");
      if (id > 0) set.element_ids.push_back(block.shifted(IdFamily::element, id));
    }
  }
  const auto earlier = sets.find(set.id);
  if (earlier != sets.end())
    throw InputError(set.location, std::string(family) + " set " + std::to_string(set.id) +
                                       " is defined twice (first at " + earlier->second.location.to_string() +
                                       ")");
  sets[set.id] = set;
}

}  // namespace

void add_element_set_cards(HandlerTable& table) {
  const auto shell = [](const KeywordBlock& block, const KeywordName& name, Model& model) {
    read_element_set(block, name, model.shell_sets, "shell", "a card SID DA1 DA2 DA3 DA4 SOLVER");
  };
  table["SET_SHELL"] = {shell, true, false};
  table["SET_SHELL_LIST"] = {shell, true, false};
  table["SET_SOLID"] = {[](const KeywordBlock& block, const KeywordName& name, Model& model) {
                          read_element_set(block, name, model.solid_sets, "solid", "a card SID SOLVER");
                        },
                        true, false};
}

}  // namespace talus::cards
