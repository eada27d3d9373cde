// Builds a Model from keyword blocks: dispatches each keyword to a core card reader or to the
// material kind that claims it, counts what nothing answers to, and checks references.
#include <talus/deck_builder.hpp>

#include "../contact/initial_penetration_removal.hpp"
#include "card_readers.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include <strings.h>

namespace talus {
namespace {

const cards::HandlerTable& core_handlers() {
  static const cards::HandlerTable handlers = [] {
    cards::HandlerTable table;
    cards::add_geometry_cards(table);
    cards::add_condition_cards(table);
    cards::add_control_cards(table);
    cards::add_control_contact_cards(table);
    cards::add_segment_set_cards(table);
    cards::add_element_set_cards(table);
    cards::add_rigid_body_cards(table);
    cards::add_cross_section_cards(table);
    cards::add_mass_cards(table);
    cards::add_joint_stiffness_cards(table);
    cards::add_inertia_cards(table);
    cards::add_sensor_cards(table);
    cards::add_rigid_wall_cards(table);
    return table;
  }();
  return handlers;
}

bool starts_with(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

/// Element keywords whose records start EID PID (I8): counted per part when unsupported, with
/// the number of lines per record.
size_t lines_per_element_record(const std::string& base) {
  if (base == "ELEMENT_SHELL" || base == "ELEMENT_BEAM" || base == "ELEMENT_DISCRETE" ||
      base == "ELEMENT_SEATBELT" || base == "ELEMENT_TSHELL")
    return 1;
  if (base == "ELEMENT_SHELL_THICKNESS") return 2;
  return 0;
}

/// Notes an unsupported keyword: its count, first place, and what `talus check` can tell of it.
void count_unsupported(const KeywordBlock& block, const KeywordName& name,
                       std::map<std::string, UnsupportedKeyword>& unsupported,
                       std::vector<std::string>& order) {
  auto [entry, inserted] = unsupported.try_emplace(block.name);
  UnsupportedKeyword& keyword = entry->second;
  if (inserted) {
    keyword.keyword = "*" + block.name;
    keyword.first = block.location;
    keyword.changes_physics = !is_output_request(name.base);
    order.push_back(block.name);
  }
  ++keyword.count;
  // A light census, so that a deck of unsupported elements is still described by `talus check`.
  try {
    if (const size_t stride = lines_per_element_record(name.base)) {
      for (size_t k = 0; k < block.lines.size(); k += stride) {
        if (cards::is_blank(block.lines[k])) continue;
        FieldReader fields(block.lines[k], block);
        fields.skip(8);
        ++keyword.elements_per_part[fields.next_id(8, IdFamily::part, "PID")];
      }
    } else if ((starts_with(name.base, "MAT_") || starts_with(name.base, "SECTION_")) &&
               !block.lines.empty()) {
      const size_t start = (name.title ? 1 : 0);
      if (start < block.lines.size()) {
        FieldReader fields(block.lines[start], block);
        const IdFamily family = starts_with(name.base, "MAT_") ? IdFamily::material : IdFamily::section;
        keyword.ids.push_back(fields.next_id(10, family, "ID"));
      }
    }
  } catch (const InputError&) {
    // The census is a courtesy; a card it cannot read is still counted as unsupported.
  }
}

std::string describe_unsupported(const std::vector<const UnsupportedKeyword*>& keywords) {
  std::ostringstream text;
  text << "unsupported keyword " << keywords.front()->keyword;
  if (keywords.size() > 1) text << " and " << keywords.size() - 1 << " more";
  text << " (no loaded plugin or core reader answers to them, and they change the physics; `talus plugins` "
       << "lists what is supported):";
  for (const UnsupportedKeyword* keyword : keywords)
    text << "\n  " << keyword->keyword << ": " << keyword->count << " time(s), first at "
         << keyword->first.to_string();
  text << "\nrun with --allow-unsupported to skip them (the results then lack what they describe)";
  return text.str();
}

/// The unsupported keyword that defined `id` (a material or section), if any.
const UnsupportedKeyword* skipped_definition(const Model& model, const char* prefix, int64_t id) {
  for (const UnsupportedKeyword& keyword : model.input.unsupported)
    if (keyword.keyword.rfind(prefix, 0) == 0 &&
        std::find(keyword.ids.begin(), keyword.ids.end(), id) != keyword.ids.end())
      return &keyword;
  return nullptr;
}

void check_parts(Model& model, const PluginRegistry& registry, bool allow_unsupported) {
  std::set<int64_t> parts_with_solids;  // parts with elements of any family
  for (const ElementFamily& family : element_families())
    for (const ElementDefinition& element : model.elements_of(family.element_keyword))
      parts_with_solids.insert(element.part_id);
  for (auto it = model.parts.begin(); it != model.parts.end();) {
    const PartDefinition& part = it->second;
    const auto section = model.sections.find(part.section_id);
    const bool has_material = model.materials.count(part.material_id) > 0;
    const UnsupportedKeyword* skipped_section =
        section == model.sections.end() ? skipped_definition(model, "*SECTION_", part.section_id) : nullptr;
    const UnsupportedKeyword* skipped_material =
        has_material ? nullptr : skipped_definition(model, "*MAT_", part.material_id);
    if (skipped_section != nullptr || skipped_material != nullptr) {
      const UnsupportedKeyword& cause = skipped_section != nullptr ? *skipped_section : *skipped_material;
      const std::string reason =
          std::string(skipped_section != nullptr ? "section " : "material ") +
          std::to_string(skipped_section != nullptr ? part.section_id : part.material_id) + " is a " +
          cause.keyword + " card, which is not supported";
      if (!allow_unsupported || parts_with_solids.count(part.id))
        throw InputError(part.location, "part " + std::to_string(part.id) + ": " + reason);
      model.input.skipped_parts.push_back({part, reason});
      model.input.warnings.push_back(part.location.to_string() + ": part " + std::to_string(part.id) +
                                     " skipped: " + reason);
      it = model.parts.erase(it);
      continue;
    }
    if (section == model.sections.end())
      throw InputError(part.location, "part " + std::to_string(part.id) + ": section " +
                                          std::to_string(part.section_id) + " is not defined");
    if (!has_material)
      throw InputError(part.location, "part " + std::to_string(part.id) + ": material " +
                                          std::to_string(part.material_id) + " is not defined");
    if (part.hourglass_id != 0 && !model.hourglass.count(part.hourglass_id))
      throw InputError(part.location, "part " + std::to_string(part.id) + ": hourglass " +
                                          std::to_string(part.hourglass_id) + " is not defined");
    const ElementFamily* family = family_of_section(section->second.keyword);
    if (family == nullptr || registry.find_element(family->element_keyword, section->second.keyword,
                                                   section->second.formulation) == nullptr)
      throw InputError(section->second.location, "no loaded element kind answers to " +
                                                     section->second.keyword + " ELFORM " +
                                                     std::to_string(section->second.formulation));
    // Discrete elements' force-elongation laws carry no mass (ABI 1.2): no density to check.
    if (model.materials.at(part.material_id).kind->kinematics != TALUS_KINEMATICS_ELONGATION &&
        !(model.materials.at(part.material_id).density() > 0.0))
      throw InputError(model.materials.at(part.material_id).location,
                       "material " + std::to_string(part.material_id) + ": density must be positive");
    ++it;
  }
}

void check_references(Model& model, const PluginRegistry& registry, bool allow_unsupported) {
  check_parts(model, registry, allow_unsupported);
  for (const ElementFamily& family : element_families())
    for (const ElementDefinition& element : model.elements_of(family.element_keyword)) {
      const auto part = model.parts.find(element.part_id);
      if (part == model.parts.end())
        throw InputError(element.location, "element " + std::to_string(element.id) + ": part " +
                                               std::to_string(element.part_id) + " is not defined (*PART)");
      const std::string& section_keyword = model.sections.at(part->second.section_id).keyword;
      if (section_keyword != family.section_keyword)
        throw InputError(element.location, std::string(family.element_keyword) + " " +
                                               std::to_string(element.id) + ": its part " +
                                               std::to_string(element.part_id) + " has a " + section_keyword +
                                               ", not a " + family.section_keyword);
      for (int64_t node_id : element.node_ids) model.nodes.index(node_id, element.location);
    }
  for (size_t k = 0; k < model.histories.node_ids.size(); ++k)
    if (!model.nodes.index_of_id.count(model.histories.node_ids[k]))
      throw InputError(
          model.histories.node_locations[k],
          "*DATABASE_HISTORY_NODE: node " + std::to_string(model.histories.node_ids[k]) + " is not defined");
  if (model.histories.solid_ids.empty()) return;
  std::set<int64_t> solid_ids;
  for (const ElementDefinition& element : model.solids) solid_ids.insert(element.id);
  for (size_t k = 0; k < model.histories.solid_ids.size(); ++k)
    if (!solid_ids.count(model.histories.solid_ids[k]))
      throw InputError(model.histories.solid_locations[k], "*DATABASE_HISTORY_SOLID: element " +
                                                               std::to_string(model.histories.solid_ids[k]) +
                                                               " is not defined");
}

/// Every material parameter flagged TALUS_PARAMETER_CURVE must name a *DEFINE_CURVE of the deck
/// (0 means "no curve" and is left to the kind); the error names the material card's line.
void check_material_curves(const Model& model) {
  for (const auto& [id, material] : model.materials)
    for (uint32_t k = 0; k < material.kind->n_parameters; ++k) {
      const talus_parameter& parameter = material.kind->parameters[k];
      if (!(parameter.flags & TALUS_PARAMETER_CURVE)) continue;
      const double value = material.props[k];
      if (value == 0.0) continue;
      const auto curve_id = static_cast<int64_t>(value);
      if (static_cast<double>(curve_id) != value || !model.curves.count(curve_id))
        throw InputError(material.location, material.keyword + " (material " + std::to_string(id) +
                                                "): " + parameter.name + " = " + std::to_string(curve_id) +
                                                " names no *DEFINE_CURVE in the deck (" + parameter.doc +
                                                ")");
    }
}

/// The pass a keyword is read in: curves, sets and nodes first (later cards refer to them
/// wherever they stand in the deck), then elements, then the rest.
int pass_of(const std::string& base) {
  if (base == "DEFINE_CURVE" || base == "SET_NODE_LIST" || base == "SET_PART_LIST" || base == "NODE")
    return 0;
  if (base == "ELEMENT_SOLID" || base == "ELEMENT_SHELL" || base == "ELEMENT_SHELL_THICKNESS" ||
      base == "ELEMENT_BEAM" || base == "ELEMENT_DISCRETE")
    return 1;
  return 2;
}

}  // namespace

bool is_output_request(const std::string& keyword) {
  static const std::set<std::string> exact = {"CONTROL_OUTPUT", "CONTROL_ENERGY", "CONTROL_CPU",
                                              "CONTROL_PARALLEL", "CONTROL_DEBUG"};
  return starts_with(keyword, "DATABASE_") || starts_with(keyword, "CONTROL_MPP_") ||
         exact.count(keyword) > 0;
}

const std::vector<std::string>& core_keywords() {
  static const std::vector<std::string> keywords = [] {
    std::vector<std::string> names;
    for (const auto& [name, handler] : core_handlers()) names.push_back("*" + name);
    for (const char* name :
         {"*INCLUDE", "*INCLUDE_PATH", "*INCLUDE_PATH_RELATIVE", "*INCLUDE_TRANSFORM", "*PARAMETER",
          "*PARAMETER_LOCAL", "*PARAMETER_EXPRESSION", "*PARAMETER_EXPRESSION_LOCAL",
          "*PARAMETER_DUPLICATION", "*KEYWORD", "*TITLE", "*COMMENT", "*END"})
      names.push_back(name);
    std::sort(names.begin(), names.end());
    return names;
  }();
  return keywords;
}

Model build_model(const Deck& deck, const PluginRegistry& registry, const std::string& source_file,
                  const BuildOptions& options) {
  Model model;
  model.title = deck.title;
  model.source_file = source_file;
  for (const DeckFile& file : deck.files) model.input.files.push_back(file.path);
  model.input.parameters = deck.global_parameters().size();
  model.input.warnings = deck.warnings;
  std::map<std::string, UnsupportedKeyword> unsupported;
  std::vector<std::string> unsupported_order;
  for (int pass = 0; pass < 3; ++pass) {
    for (const KeywordBlock& block : deck.blocks) {
      const KeywordName name = split_keyword_options(block.name);
      if (pass != pass_of(name.base)) continue;
      const auto handler = core_handlers().find(name.base);
      if (handler != core_handlers().end()) {
        // An option the reader does not know (e.g. *DATABASE_HISTORY_NODE_ID) makes the keyword one
        // Talus cannot read: it is counted with the others, not refused on its own.
        if ((name.title && !handler->second.title) || (name.id && !handler->second.id)) {
          count_unsupported(block, name, unsupported, unsupported_order);
          continue;
        }
        handler->second.read(block, name, model);
        continue;
      }
      if (const MaterialKindEntry* entry = registry.find_material_by_keyword("*" + name.base)) {
        for (uint32_t b = 0; b < entry->kind->n_keywords; ++b)
          if (strcasecmp(entry->kind->keywords[b].keyword, ("*" + name.base).c_str()) == 0) {
            cards::read_material(block, name, *entry, entry->kind->keywords[b], model);
            break;
          }
        continue;
      }
      if (const ContactKindEntry* contact =
              registry.find_contact_by_keyword("*" + cards::contact_keyword_options(name, nullptr).base)) {
        cards::read_contact(block, name, *contact, model);
        continue;
      }
      if (cards::read_element_family_keyword(block, name, registry, model)) continue;
      count_unsupported(block, name, unsupported, unsupported_order);
    }
  }
  std::vector<const UnsupportedKeyword*> physics;
  for (const std::string& keyword : unsupported_order) {
    const UnsupportedKeyword& entry = unsupported.at(keyword);
    model.input.unsupported.push_back(entry);
    if (entry.changes_physics) physics.push_back(&unsupported.at(keyword));
    const std::string what = entry.changes_physics
                                 ? " is not supported and was skipped (--allow-unsupported)"
                                 : " is an output request Talus does not write yet; ignored";
    model.input.warnings.push_back(entry.first.to_string() + ": " + entry.keyword + what + " (" +
                                   std::to_string(entry.count) + " time(s))");
  }
  if (!physics.empty() && !options.allow_unsupported)
    throw InputError(physics.front()->first, describe_unsupported(physics));
  if (!(model.controls.end_time > 0.0) && model.controls.end_cycle <= 0)
    throw InputError({source_file, 0, 0},
                     "no termination: give *CONTROL_TERMINATION with ENDTIM > 0 (or ENDCYC)");
  check_references(model, registry, options.allow_unsupported);
  check_material_curves(model);
  cards::check_rigid_body_references(model);
  cards::check_joint_stiffness_references(model);
  cards::check_inertia_references(model);
  // *CONTROL_CONTACT IGNORE = 0: slave nodes that start inside a master surface are moved onto
  // it before anything is built from the geometry.
  for (std::string& line : remove_initial_penetrations(model))
    model.input.warnings.push_back(std::move(line));
  return model;
}

Model read_model(const std::filesystem::path& deck_file, const PluginRegistry& registry,
                 const ReadOptions& read_options, const BuildOptions& build_options) {
  const Deck deck = read_deck_file(deck_file, read_options);
  return build_model(deck, registry, deck_file.string(), build_options);
}

}  // namespace talus
