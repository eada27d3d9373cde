// *CONTACT_... cards for a loaded contact kind (ABI 1.3). Every LS-DYNA automatic contact shares
// one layout (Keyword User's Manual, volume I, *CONTACT):
//   _ID     CID (I10), HEADING (A70)
//   card 1  SSID MSID SSTYP MSTYP SBOXID MBOXID SPR MPR
//   card 2  FS FD DC VC VDC PENCHK BT DT
//   card 3  SFS SFM SST MST SFST SFMT FSF VSF
//   card A  SOFT SOFSCL LCIDAB MAXPAR SBOPT DEPTH BSORT FRCFRQ   (optional)
//   card B  PENMAX THKOPT SHLTHK SNLOG ISYM I2D3D SLDTHK SLDSTF  (optional)
// The core reads the sides, BT, DT, BSORT and the shell contact thicknesses SST, MST, SFST, SFMT
// (for single surface, SSID = 0 is every part, as in LS-DYNA); every other field goes to the kind's parameter
// of the same name. A field that neither the core nor the kind takes must be blank or its LS-DYNA default:
// anything else is refused by name, at its place in the deck.
#include "card_readers.hpp"

#include <strings.h>

#include <cmath>

namespace talus::cards {
namespace {

struct ContactField {
  const char* name;
  double lsdyna_default;
};

// The fields of cards 2, 3, A and B (card 1 is the core's), in order, with LS-DYNA's defaults.
const ContactField contact_cards[4][8] = {
    {{"FS", 0}, {"FD", 0}, {"DC", 0}, {"VC", 0}, {"VDC", 0}, {"PENCHK", 0}, {"BT", 0}, {"DT", 1e20}},
    {{"SFS", 1}, {"SFM", 1}, {"SST", 0}, {"MST", 0}, {"SFST", 1}, {"SFMT", 1}, {"FSF", 1}, {"VSF", 1}},
    {{"SOFT", 0},
     {"SOFSCL", 0.1},
     {"LCIDAB", 0},
     {"MAXPAR", 1.025},
     {"SBOPT", 2},
     {"DEPTH", 2},
     {"BSORT", 0},
     {"FRCFRQ", 1}},
    {{"PENMAX", 0},
     {"THKOPT", 0},
     {"SHLTHK", 0},
     {"SNLOG", 0},
     {"ISYM", 0},
     {"I2D3D", 0},
     {"SLDTHK", 0},
     {"SLDSTF", 0}},
};

int parameter_index(const talus_contact_kind& kind, const char* name) {
  for (uint32_t k = 0; k < kind.n_parameters; ++k)
    if (strcasecmp(kind.parameters[k].name, name) == 0) return static_cast<int>(k);
  return -1;
}

/// SSTYP or MSTYP: LS-DYNA's codes 0 (segment set), 1 (shell element set, *SET_SHELL), 2 (part
/// set), 3 (part), 4 (node set, slave side only), 5 (all parts); 6 and 7 (part sets left out,
/// branches) are refused.
int read_side_type(FieldReader& fields, const KeywordBlock& block, const char* name, bool slave) {
  const int type = fields.next_int32(10, 0, name);
  const bool supported = (type >= 0 && type <= 3) || type == 5 || (slave && type == 4);
  if (!supported)
    throw InputError(fields.last_location(),
                     "*" + block.name + ": " + name + " = " + std::to_string(type) +
                         " is not supported yet; give 0 (segment set), 1 (shell element set), 2 (part set), "
                         "3 (part), 5 (all parts)" +
                         (slave ? " or 4 (node set)" : ""));
  return type;
}

/// The _MPP cards (after the ID and title cards, before card 1):
///   MPP 1  IGNORE BCKT LCBCKT NS2TRK INITITR PARMAX UNUSED CPARM8
///   MPP 2  (present when its line starts with '&') CHKSEGS PENSF GRPABLE
/// IGNORE is the interface's initial-penetration option; 0 or blank defers to *CONTROL_CONTACT
/// IGNORE (LS-DYNA: "EQ.0: take the default value from the fourth card of *CONTROL_CONTACT"), so
/// only 1 and 2 override it. The others tune LS-DYNA's distributed search (bucket sort frequency,
/// tracked segments, iterations) and do not change what Talus computes: they are read and left.
/// Returns the number of cards read.
size_t read_mpp_cards(const KeywordBlock& block, size_t start, ContactDefinition& contact) {
  require_lines(block, start + 1, "the _MPP card IGNORE BCKT LCBCKT NS2TRK INITITR PARMAX");
  FieldReader fields(block.lines[start], block);
  const double read = fields.next_real(10, std::nan(""), "IGNORE");  // blank: NaN
  const double ignore = std::isnan(read) ? 0.0 : read;
  if (ignore != 0.0 && ignore != 1.0 && ignore != 2.0)
    throw InputError(fields.last_location(),
                     "*" + block.name + ": IGNORE = " + std::to_string(ignore) +
                         " (0 or blank: as *CONTROL_CONTACT IGNORE; 1, 2: take initial "
                         "penetrations as the reference)");
  if (ignore != 0.0) contact.ignore_initial_penetration = static_cast<int>(ignore);  // else the control's
  for (const char* ignored : {"BCKT", "LCBCKT", "NS2TRK", "INITITR", "PARMAX", "UNUSED", "CPARM8"})
    (void)fields.next_real(10, 0.0, ignored);
  const bool second = block.lines.size() > start + 1 && block.lines[start + 1].text.rfind('&', 0) == 0;
  return second ? 2 : 1;
}

}  // namespace

KeywordName contact_keyword_options(const KeywordName& name, bool* mpp) {
  KeywordName result = name;
  bool found_mpp = false;
  auto strip = [&result](const std::string& option) {
    if (result.base.size() > option.size() &&
        result.base.compare(result.base.size() - option.size(), option.size(), option) == 0) {
      result.base.erase(result.base.size() - option.size());
      return true;
    }
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    if (strip("_MPP")) found_mpp = changed = true;
    if (strip("_TITLE")) result.title = changed = true;
    if (strip("_ID")) result.id = changed = true;
  }
  if (mpp != nullptr) *mpp = found_mpp;
  return result;
}

void read_contact(const KeywordBlock& block, const KeywordName& given_name, const ContactKindEntry& entry,
                  Model& model) {
  const talus_contact_kind& kind = *entry.kind;
  bool mpp = false;
  const KeywordName name = contact_keyword_options(given_name, &mpp);
  ContactDefinition contact;
  contact.keyword = "*" + name.base;
  contact.kind = entry.kind;
  contact.id = static_cast<int64_t>(model.contacts.size()) + 1;
  size_t start = 0;
  if (name.id) {
    require_lines(block, 1, "an ID card CID HEADING first");
    FieldReader fields(block.lines[0], block);
    contact.id = fields.next_id(10, IdFamily::other, "CID");
    if (contact.id <= 0)
      throw InputError(fields.last_location(), "*" + block.name + ": CID must be positive");
    contact.title = leading_text(block.lines[0], 80);
    start = 1;
  }
  if (name.title) {
    require_lines(block, start + 1, "a title card first");
    contact.title = leading_text(block.lines[start], 80);
    ++start;
  }
  if (mpp) start += read_mpp_cards(block, start, contact);
  for (const ContactDefinition& other : model.contacts)
    if (other.id == contact.id)
      throw InputError(block.location, "*" + block.name + ": contact " + std::to_string(contact.id) +
                                           " is defined twice (the first at " + other.location.to_string() +
                                           ")");
  require_lines(block, start + 3, "cards 1 to 3 (SSID ..., FS ..., SFS ...)");

  FieldReader first(block.lines[start], block);
  // SSID/MSID as read: the include offset is the part's (IDPOFF) for a part (type 3), else the
  // set's (IDSOFF), applied once the types are read (side_id_family below).
  contact.slave_id = first.next_integer(10, 0, "SSID");
  contact.location = first.last_location();
  const int64_t master_id_read = first.next_integer(10, 0, "MSID");
  // Single surface (TALUS_CONTACT_SELF): the slave side is also the master side; LS-DYNA ignores
  // MSID and MSTYP there. It needs segments, so not a node set.
  const bool self = (kind.flags & TALUS_CONTACT_SELF) != 0;
  contact.slave_type = read_side_type(first, block, "SSTYP", !self);
  const auto side_id_family = [](int type) { return type == 3 ? IdFamily::part : IdFamily::set; };
  contact.slave_id = block.shifted(side_id_family(contact.slave_type), contact.slave_id);
  if (self) {
    (void)first.next_int32(10, 0, "MSTYP");
    if (contact.slave_id == 0) contact.slave_type = 5;  // LS-DYNA: SSID = 0 is every part
    contact.master_id = contact.slave_id;
    contact.master_type = contact.slave_type;
  } else {
    contact.master_type = read_side_type(first, block, "MSTYP", false);
    contact.master_id = block.shifted(side_id_family(contact.master_type), master_id_read);
  }
  for (const char* box : {"SBOXID", "MBOXID"})
    if (first.next_id(10, IdFamily::define, box) != 0)
      throw InputError(first.last_location(),
                       "*" + block.name + ": " + box + " (only what lies in a box) is not supported yet");
  // SPR, MPR ask for the interface forces in LS-DYNA's intfor file: Talus writes its history anyway.

  contact.props.resize(kind.n_parameters);
  std::vector<bool> given(kind.n_parameters, false);
  for (uint32_t k = 0; k < kind.n_parameters; ++k) contact.props[k] = kind.parameters[k].default_value;
  const size_t n_optional = block.lines.size() - (start + 3);
  if (n_optional > 2)
    throw InputError(
        block.lines[start + 5].location(),
        "*" + block.name + ": optional cards beyond A and B (C, D, E ...) are not supported yet");
  for (size_t card = 0; card < 2 + n_optional; ++card) {
    FieldReader fields(block.lines[start + 1 + card], block);
    for (const ContactField& field : contact_cards[card]) {
      const int index = parameter_index(kind, field.name);
      const std::string field_name = field.name;
      const bool thickness_field =
          field_name == "SST" || field_name == "MST" || field_name == "SFST" || field_name == "SFMT";
      const bool core_field =
          field_name == "BT" || field_name == "DT" || field_name == "BSORT" || thickness_field;
      const double fallback =
          index >= 0 ? kind.parameters[static_cast<size_t>(index)].default_value : field.lsdyna_default;
      // A blank field reads as NaN here, so blank and "given as the default" stay apart.
      const double read = fields.next_real(10, std::nan(""), field.name);
      const bool blank = std::isnan(read);
      const double value = blank ? fallback : read;
      if (field_name == "BT") {
        contact.birth = value;
      } else if (field_name == "DT") {
        contact.death = value == 0.0 ? 1e20 : value;  // LS-DYNA: 0 is the default 1e20
      } else if (field_name == "BSORT") {
        if (value < 0.0 || value > 1e9 || value != std::floor(value))
          throw InputError(
              fields.last_location(),
              "*" + block.name + ": BSORT must be a whole number of cycles (0: chosen by the core)");
        contact.sort_interval = static_cast<int64_t>(value);
      }
      if (thickness_field) {  // shell contact thickness and its scale (shell_segments.hpp)
        if (value < 0.0)
          throw InputError(fields.last_location(),
                           "*" + block.name + ": " + field_name + " must not be negative");
        (field_name == "SST"    ? contact.slave_shell_thickness
         : field_name == "MST"  ? contact.master_shell_thickness
         : field_name == "SFST" ? contact.slave_thickness_scale
                                : contact.master_thickness_scale) =
            value == 0.0 && field_name.rfind("SF", 0) == 0 ? 1.0 : value;  // SFST, SFMT: 0 is the default 1
      }
      if (core_field) continue;
      if (index >= 0) {
        const talus_parameter& parameter = kind.parameters[static_cast<size_t>(index)];
        if (value < parameter.lower_bound || value > parameter.upper_bound)
          throw InputError(fields.last_location(), "*" + block.name + ": " + field_name + " = " +
                                                       std::to_string(value) + " is out of its bounds (" +
                                                       parameter.doc + ")");
        contact.props[static_cast<size_t>(index)] = value;
        given[static_cast<size_t>(index)] = !blank;
      } else if (!blank && value != field.lsdyna_default) {
        throw InputError(fields.last_location(), "*" + block.name + ": " + field_name + " = " +
                                                     std::to_string(value) +
                                                     " is not supported by contact kind '" + kind.name +
                                                     "' (leave it blank or at its default)");
      }
    }
  }
  for (uint32_t k = 0; k < kind.n_parameters; ++k)
    if ((kind.parameters[k].flags & TALUS_PARAMETER_REQUIRED) && !given[k])
      throw InputError(contact.location, "*" + block.name + ": " + kind.parameters[k].name +
                                             " is required (" + kind.parameters[k].doc + ")");
  if (contact.death < contact.birth)
    throw InputError(contact.location, "*" + block.name + ": DT (death) is before BT (birth)");
  if (kind.check_parameters != nullptr) {
    char message[512] = {0};
    if (kind.check_parameters(contact.props.data(), message, sizeof(message)) != TALUS_STATUS_OK) {
      message[sizeof(message) - 1] = '\0';
      throw InputError(contact.location, "*" + block.name + ": " + message);
    }
  }
  model.contacts.push_back(std::move(contact));
}

}  // namespace talus::cards
