// *SET_SHELL and *SET_SHELL_LIST (and _TITLE): shell element sets, the sides of contact cards with
// SSTYP/MSTYP 1 (Keyword User's Manual, volume I, *SET_SHELL):
//   card 1  SID DA1 DA2 DA3 DA4 SOLVER   only SID is used (the attributes name no Talus property)
//   then    K1 ... K8                    eight shell element ids (I10) per line, blank or 0 skipped,
//                                        negative refused; SID must be positive
// The ids are those of *ELEMENT_SHELL, shifted as the block's *INCLUDE_TRANSFORM shifts element
// ids (as *SET_SOLID's are). What they name is checked where a set is used (a contact side:
// core/src/contact/contact_surfaces.cpp), since the elements may come later in the deck.
#include "card_readers.hpp"

namespace talus::cards {
namespace {

void read_set_shell(const KeywordBlock& block, const KeywordName& name, Model& model) {
  ElementSet set;
  const size_t start = first_card(block, name, &set.title);
  require_lines(block, start + 1, "a card SID DA1 DA2 DA3 DA4 SOLVER");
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
  if (model.shell_sets.count(set.id))
    throw InputError(set.location, "shell set " + std::to_string(set.id) + " is defined twice (first at " +
                                       model.shell_sets.at(set.id).location.to_string() + ")");
  model.shell_sets[set.id] = set;
}

}  // namespace

void add_element_set_cards(HandlerTable& table) {
  table["SET_SHELL"] = {read_set_shell, true, false};
  table["SET_SHELL_LIST"] = {read_set_shell, true, false};
}

}  // namespace talus::cards
