// C++ view of a material block and a CRTP base that turns a law into a talus_material_kind.
//
// A law is a struct with
//   static constexpr const char* name, doc;
//   static constexpr std::array<talus_parameter, N> parameters;      (must contain "density")
//   static constexpr std::array<talus_state_variable, M> state_variables;  (may be empty)
//   static constexpr std::array<talus_keyword_binding, K> keywords;
//   static constexpr uint32_t kinematics;   (one talus_material_kinematics bit)
//   static void update(talus::sdk::MaterialPoints& points);  (may throw)
// and optionally
//   static int check_parameters(const double* props, char* message, uint32_t capacity);
// for relations between parameters beyond their bounds (may throw), and
//   static double contact_bulk_modulus(const double* props);
// the bulk modulus of the contact penalty stiffness (talus_material_properties; a law without it
// gets 0, so contact on its parts is refused). The density the core takes is the parameter
// "density" of the law's schema (0 for a force-elongation law without one). `material_kind<Law>()`
// gives the C table entry; TALUS_DEFINE_MATERIAL_PLUGIN(ID, VERSION, Law...) a whole plugin.
#pragma once

#include <talus/abi.h>
#include <talus/sdk/plugin.hpp>
#include <talus/sdk/schema.hpp>

#include <array>
#include <concepts>
#include <stdexcept>
#include <string>

namespace talus::sdk {

/// Voigt component indices, in the ABI's order.
enum Voigt : int { xx = 0, yy = 1, zz = 2, xy = 3, yz = 4, zx = 5 };

/// Thrown by a law to say which point it cannot handle; the element then names that element.
class PointError : public std::runtime_error {
 public:
  PointError(int point, const std::string& what) : std::runtime_error(what), point_(point) {}
  int point() const { return point_; }

 private:
  int point_;
};

/// Typed access to a block of material points; index i runs over [0, n).
class MaterialPoints {
 public:
  explicit MaterialPoints(const talus_material_block& block) : block_(block) {}

  int n() const { return block_.n; }
  int ld() const { return block_.ld; }
  double time() const { return block_.time; }
  double dt() const { return block_.dt; }
  double prop(int k) const { return block_.props[k]; }

  /// Strain increment component c (Voigt, engineering shear) of point i.
  double strain_increment(int c, int i) const { return block_.strain_increment[c * ld() + i]; }
  /// Deformation gradient F_rs of point i.
  double deformation_gradient(int r, int s, int i) const {
    return block_.deformation_gradient[(3 * r + s) * ld() + i];
  }
  double relative_volume(int i) const { return block_.relative_volume[i]; }
  double stress_old(int c, int i) const { return block_.stress_old[c * ld() + i]; }
  double& stress_new(int c, int i) const { return block_.stress_new[c * ld() + i]; }
  double state_old(int k, int i) const { return block_.state_old[k * ld() + i]; }
  double& state_new(int k, int i) const { return block_.state_new[k * ld() + i]; }
  double& wave_speed(int i) const { return block_.wave_speed[i]; }
  int32_t& failed(int i) const { return block_.failed[i]; }
  /// Stops the update with a reason attached to point i.
  [[noreturn]] void fail(int i, const std::string& reason) const { throw PointError(i, reason); }

  const talus_material_block& raw() const { return block_; }

 private:
  const talus_material_block& block_;
};

template <class Law>
int material_update_entry(const talus_material_block* block) {
  if (block->error_item != nullptr) *block->error_item = -1;
  return guarded_call(block->message, block->message_capacity, [block]() {
    MaterialPoints points(*block);
    try {
      Law::update(points);
    } catch (const PointError& error) {
      if (block->error_item != nullptr) *block->error_item = error.point();
      write_message(block->message, block->message_capacity, error.what());
      return static_cast<int>(TALUS_STATUS_ERROR);
    }
    return static_cast<int>(TALUS_STATUS_OK);
  });
}

/// Whether a law checks relations between its parameters.
template <class Law>
concept ChecksParameters = requires(const double* props, char* message, uint32_t capacity) {
  { Law::check_parameters(props, message, capacity) } -> std::convertible_to<int>;
};

template <class Law>
int material_check_entry(const double* props, char* message, uint32_t capacity) {
  return guarded_call(message, capacity, [&]() { return Law::check_parameters(props, message, capacity); });
}

/// Whether a law states the bulk modulus of its contact penalty stiffness.
template <class Law>
concept StatesContactBulkModulus = requires(const double* props) {
  { Law::contact_bulk_modulus(props) } -> std::convertible_to<double>;
};

/// Whether two C strings are equal, at compile time.
constexpr bool same_text(const char* a, const char* b) {
  size_t c = 0;
  while (a[c] != '\0' && a[c] == b[c]) ++c;
  return a[c] == b[c];
}

/// The index of the law's parameter "density", or -1 (found when the table is built).
template <class Law>
constexpr int density_parameter_index() {
  for (size_t k = 0; k < Law::parameters.size(); ++k)
    if (same_text(Law::parameters[k].name, "density")) return static_cast<int>(k);
  return -1;
}

/// The E / (3 (1 - 2 min(nu, 0.49))) of talus_material_properties::contact_bulk_modulus.
constexpr double bulk_modulus_from_youngs_modulus(double youngs_modulus, double poisson_ratio) {
  const double ratio = poisson_ratio < 0.49 ? poisson_ratio : 0.49;
  return youngs_modulus / (3.0 * (1.0 - 2.0 * ratio));
}

template <class Law>
int material_properties_entry(const double* props, talus_material_properties* properties, char* message,
                              uint32_t capacity) {
  return guarded_call(message, capacity, [&]() {
    constexpr int density = density_parameter_index<Law>();
    static_assert(density >= 0 || Law::kinematics == TALUS_KINEMATICS_ELONGATION,
                  "a material law of solids or shells declares a parameter \"density\"");
    static_assert(density < 0 || same_text(Law::parameters[density].dimension, "density"),
                  "the parameter \"density\" has the dimension \"density\" (units convert by it)");
    properties->density = density >= 0 ? props[density] : 0.0;
    properties->contact_bulk_modulus = 0.0;
    if constexpr (StatesContactBulkModulus<Law>)
      properties->contact_bulk_modulus = Law::contact_bulk_modulus(props);
    return static_cast<int>(TALUS_STATUS_OK);
  });
}

/// The C table entry for a law; see the header comment for what Law must provide.
template <class Law>
constexpr talus_material_kind material_kind() {
  talus_material_kind kind{sizeof(talus_material_kind),
                           Law::name,
                           Law::doc,
                           Law::parameters.data(),
                           static_cast<uint32_t>(Law::parameters.size()),
                           Law::state_variables.size() ? Law::state_variables.data() : nullptr,
                           static_cast<uint32_t>(Law::state_variables.size()),
                           Law::keywords.data(),
                           static_cast<uint32_t>(Law::keywords.size()),
                           Law::kinematics,
                           nullptr,
                           &material_update_entry<Law>,
                           &material_properties_entry<Law>};
  if constexpr (ChecksParameters<Law>) kind.check_parameters = &material_check_entry<Law>;
  return kind;
}

/// The kinds, factory and tables of a plugin that offers only materials.
template <class... Laws>
struct MaterialPlugin {
  static constexpr std::array<talus_material_kind, sizeof...(Laws)> kinds = {material_kind<Laws>()...};
  static constexpr talus_material_factory factory = {sizeof(talus_material_factory), kinds.data(),
                                                     static_cast<uint32_t>(kinds.size())};
  static const PluginTables& tables() {
    static const PluginTables plugin_tables{&factory, nullptr, nullptr, nullptr};
    return plugin_tables;
  }
};

}  // namespace talus::sdk

/// Defines the entry point of a plugin whose kinds are the material laws given, e.g.
/// TALUS_DEFINE_MATERIAL_PLUGIN("org.example.materials.foam", "1.0.0", Foam).
#define TALUS_DEFINE_MATERIAL_PLUGIN(PLUGIN_ID, PLUGIN_VERSION, ...) \
  TALUS_DEFINE_PLUGIN(PLUGIN_ID, PLUGIN_VERSION, (::talus::sdk::MaterialPlugin<__VA_ARGS__>::tables))
