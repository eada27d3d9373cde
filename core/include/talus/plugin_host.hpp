// Loading plugins and keeping the registry of the kinds they provide.
//
// A plugin is a shared library exporting talus_plugin_entry_v1. It is opened with
// dlopen(RTLD_NOW | RTLD_LOCAL); its descriptor is validated, init() is called with the host
// services, and its kinds are registered by name. Every outcome has a status and a message.
#pragma once

#include <talus/abi.h>
#include <talus/curve.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace talus {

enum class LoadStatus {
  ok,
  not_found,
  dlopen_failed,
  no_entry,
  abi_mismatch,
  init_failed,
  invalid_descriptor,
  duplicate_name,
};

/// "OK", "NOT_FOUND", ... as the architecture names them.
const char* to_string(LoadStatus status);

struct LoadResult {
  LoadStatus status = LoadStatus::ok;
  std::string message;  ///< what happened, naming the library
  std::filesystem::path path;
};

/// Where a kind came from, for the run record.
struct KindOrigin {
  std::string plugin_id;
  std::string plugin_version;
  std::string build_tag;
  std::filesystem::path library;
};

struct MaterialKindEntry {
  const talus_material_kind* kind = nullptr;
  KindOrigin origin;
};

struct ElementKindEntry {
  const talus_element_kind* kind = nullptr;
  KindOrigin origin;
};

/// A contact kind (ABI 1.3, talus.contact.v1; plugins/contact/README.md).
struct ContactKindEntry {
  const talus_contact_kind* kind = nullptr;
  KindOrigin origin;
};

/// ABI 1.3: an injury criterion.
struct InjuryKindEntry {
  const talus_injury_kind* kind = nullptr;
  KindOrigin origin;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads one library. On any status but ok nothing of it is registered and it is closed.
  LoadResult load(const std::filesystem::path& library);

  /// Loads every lib*.so in a folder, in name order; returns one result per library. A library
  /// already loaded from the same file is skipped with status OK.
  std::vector<LoadResult> load_directory(const std::filesystem::path& folder);

  /// Loads the built-in plugins (next to the core library), then TALUS_PLUGIN_PATH (':'-separated
  /// folders or files), then `extra_paths`. Throws RunError listing every library that failed.
  void load_default_plugins(const std::vector<std::filesystem::path>& extra_paths = {});

  const MaterialKindEntry* find_material_by_keyword(const std::string& keyword) const;
  const MaterialKindEntry* find_material(const std::string& name) const;
  const ElementKindEntry* find_element(const std::string& element_keyword, const std::string& section_keyword,
                                       int formulation) const;
  /// The kind a section keyword and formulation select, whatever its element keyword (a section
  /// card is read before the elements that use it are known); null when none.
  const ElementKindEntry* find_element_by_section(const std::string& section_keyword, int formulation) const;
  /// Whether some loaded element kind answers to this element (or section) keyword.
  bool has_element_keyword(const std::string& element_keyword) const;
  bool has_section_keyword(const std::string& section_keyword) const;
  const MaterialKindEntry* origin_of(const talus_material_kind* kind) const;
  const ElementKindEntry* origin_of(const talus_element_kind* kind) const;

  const std::vector<MaterialKindEntry>& materials() const { return materials_; }
  const std::vector<ElementKindEntry>& elements() const { return elements_; }
  const std::vector<ContactKindEntry>& contacts() const { return contacts_; }
  /// The contact kind a *CONTACT_... keyword (options _ID, _TITLE stripped) selects, or null.
  const ContactKindEntry* find_contact_by_keyword(const std::string& keyword) const;
  /// ABI 1.3: the injury criteria, and one by name (null when none).
  const std::vector<InjuryKindEntry>& injuries() const { return injuries_; }
  const InjuryKindEntry* find_injury(const std::string& name) const;
  /// Every keyword some loaded kind answers to (upper case, with '*').
  std::vector<std::string> claimed_keywords() const;

  /// The built-in plugin folder: <folder of libtalus_core>/talus/plugins.
  static std::filesystem::path builtin_plugin_directory();

  /// Makes `curves` the load curves plugins evaluate through the host services
  /// (evaluate_curve, get_curve_points) until clear_run_curves; the map must stay alive and
  /// unchanged until then. One run at a time per registry: throws RunError when another set of
  /// curves is registered. Const because it changes no kind, only what the services answer.
  void register_run_curves(const std::map<int64_t, Curve>& curves) const;
  /// Forgets the curves `curves` registered (nothing happens if others are registered).
  void clear_run_curves(const std::map<int64_t, Curve>& curves) const;

  /// What the host services answer from (opaque outside plugin_host.cpp).
  struct HostContext;

 private:
  struct Library;
  std::unique_ptr<HostContext> host_context_;
  std::vector<std::unique_ptr<Library>> libraries_;
  std::vector<MaterialKindEntry> materials_;
  std::vector<ElementKindEntry> elements_;
  std::vector<InjuryKindEntry> injuries_;
  talus_host_api host_api_{};
  std::vector<ContactKindEntry> contacts_;
};

/// Checks one material kind's table, of a plugin built against ABI 1.`plugin_abi_minor`;
/// returns an empty string when valid, else the reason.
std::string validate_material_kind(const talus_material_kind& kind,
                                   uint32_t plugin_abi_minor = TALUS_ABI_VERSION_MINOR);
std::string validate_element_kind(const talus_element_kind& kind);
std::string validate_contact_kind(const talus_contact_kind& kind);
/// Checks an injury kind's table (units, CFC classes, roles); injury_kind_validation.cpp.
std::string validate_injury_kind(const talus_injury_kind& kind);

}  // namespace talus
