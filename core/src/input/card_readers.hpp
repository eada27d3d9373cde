// What the core's card readers share: the handler table and small helpers for cards. Internal to
// the deck builder; layouts follow docs/keywords.md.
#pragma once

#include <talus/keyword_reader.hpp>
#include <talus/model.hpp>
#include <talus/plugin_host.hpp>

#include <functional>
#include <map>
#include <string>

namespace talus::cards {

using Reader = std::function<void(const KeywordBlock&, const KeywordName&, Model&)>;

/// A core card reader and the keyword options (_TITLE, _ID) it understands.
struct Handler {
  Reader read;
  bool title = false;
  bool id = false;
};

using HandlerTable = std::map<std::string, Handler>;

void add_geometry_cards(HandlerTable& table);    // nodes, elements, parts, sections, sets
void add_condition_cards(HandlerTable& table);   // curves, constraints, motions, velocities, loads
void add_control_cards(HandlerTable& table);     // controls, hourglass, output requests
void add_rigid_body_cards(HandlerTable& table);  // *MAT_RIGID, rigid-body constraints, joints

/// *CONTROL_CONTACT (control_contact_cards.cpp) and *SET_SEGMENT (segment_set_cards.cpp).
void add_control_contact_cards(HandlerTable& table);
void add_segment_set_cards(HandlerTable& table);
/// *SET_SHELL and *SET_SHELL_LIST (element_set_cards.cpp).
void add_element_set_cards(HandlerTable& table);

/// Checks the part references of rigid-body cards once the whole deck is read.
void check_rigid_body_references(const Model& model);
/// Cross sections and the solid sets they name; point masses (and the refused inertias).
void add_cross_section_cards(HandlerTable& table);
void add_mass_cards(HandlerTable& table);
/// *DEFINE_COORDINATE_NODES/_SYSTEM, *CONSTRAINED_JOINT_STIFFNESS_GENERALIZED; their references
/// (coordinate systems, joints) are checked once the whole deck is read.
void add_joint_stiffness_cards(HandlerTable& table);
void check_joint_stiffness_references(const Model& model);
/// *PART_INERTIA and *ELEMENT_INERTIA; a part inertia's part must be rigid (checked at the end).
void add_inertia_cards(HandlerTable& table);
void check_inertia_references(const Model& model);
/// Node sensors: gauge lengths, relative motion, accelerometers, landmark angles.
void add_sensor_cards(HandlerTable& table);
/// *RIGIDWALL_PLANAR and its _FINITE, _MOVING options (core/src/contact/rigid_walls.hpp).
void add_rigid_wall_cards(HandlerTable& table);

/// Reads a material card through the kind's keyword binding.
void read_material(const KeywordBlock& block, const KeywordName& name, const MaterialKindEntry& entry,
                   const talus_keyword_binding& binding, Model& model);

/// The options of a *CONTACT_... keyword: _MPP (sets *mpp) besides _ID and _TITLE, in any order.
KeywordName contact_keyword_options(const KeywordName& name, bool* mpp);
/// Reads a *CONTACT_... card for the contact kind that answers to it (contact_cards.cpp).
void read_contact(const KeywordBlock& block, const KeywordName& name, const ContactKindEntry& entry,
                  Model& model);

/// Reads a shell, beam or discrete element or section keyword when a loaded element kind answers
/// to its family; returns false (the keyword stays unsupported) when none does.
bool read_element_family_keyword(const KeywordBlock& block, const KeywordName& name,
                                 const PluginRegistry& registry, Model& model);

/// Readers of repeated records (nodes, elements, ids) pass over blank lines between records.
bool is_blank(const DeckLine& line);
void require_lines(const KeywordBlock& block, size_t count, const char* what);
/// Index of the first data card after the optional ID (I10 + A70) and title (A80) cards.
size_t first_card(const KeywordBlock& block, const KeywordName& name, std::string* title);
/// A text field at the start of a line (a heading, a title), trailing blanks removed.
std::string leading_text(const DeckLine& line, size_t width);
/// A field whose value only the default supports: anything else is refused with its location.
void require_default(FieldReader& fields, int width, double expected, const char* field_name,
                     const char* what);
/// Refuses a card with dimensional values in an include whose units *INCLUDE_TRANSFORM scales,
/// where the core does not know how to convert them.
void require_unscaled(const KeywordBlock& block, const char* what);
/// The unit factor of the block's include transform for a quantity of (mass, length, time) powers.
double unit_factor(const KeywordBlock& block, double mass_power, double length_power, double time_power);

}  // namespace talus::cards
