// A small, valid material law shared by the test plugins, so that each plugin file shows only
// the one thing it does differently (a wrong ABI version, a failing init, a duplicate name...).
//
// The law is isotropic linear hypoelasticity written with bulk and shear moduli:
//   sigma(n+1) = sigma(n) + (K - 2 G / 3) tr(d_epsilon) I + 2 G d_epsilon,
// with engineering shear increments (tau += G gamma) and the dilatational wave speed
// c = sqrt((K + 4 G / 3) / rho) for the stable time step.
//
// Parameters, in schema order: density, bulk_modulus, shear_modulus. Card: MID RO K G, 10 wide.
#pragma once

#include <talus/sdk/material.hpp>

#include <array>
#include <cmath>

namespace talus_test {

enum LinearParameter : int { density = 0, bulk_modulus = 1, shear_modulus = 2 };

inline constexpr std::array<talus_parameter, 3> linear_parameters = {
    talus::sdk::required_parameter("density", "Mass density in the reference configuration", "density",
                                   {0.0}),
    talus::sdk::required_parameter("bulk_modulus", "Bulk modulus K", "stress", {0.0}),
    talus::sdk::required_parameter("shear_modulus", "Shear modulus G", "stress", {0.0})};

inline constexpr std::array<talus_card_field, 4> linear_card_fields = {
    talus::sdk::field(0, 10, "id"), talus::sdk::field(0, 10, "density"),
    talus::sdk::field(0, 10, "bulk_modulus"), talus::sdk::field(0, 10, "shear_modulus")};

inline void linear_update(talus::sdk::MaterialPoints& points) {
  const double rho = points.prop(density);
  const double bulk = points.prop(bulk_modulus);
  const double shear = points.prop(shear_modulus);
  const double lame_lambda = bulk - 2.0 * shear / 3.0;
  const double wave_speed = std::sqrt((bulk + 4.0 * shear / 3.0) / rho);
  for (int i = 0; i < points.n(); ++i) {
    const double volumetric = points.strain_increment(talus::sdk::xx, i) +
                              points.strain_increment(talus::sdk::yy, i) +
                              points.strain_increment(talus::sdk::zz, i);
    for (int c = talus::sdk::xx; c <= talus::sdk::zz; ++c)
      points.stress_new(c, i) =
          points.stress_old(c, i) + lame_lambda * volumetric + 2.0 * shear * points.strain_increment(c, i);
    for (int c = talus::sdk::xy; c <= talus::sdk::zx; ++c)
      points.stress_new(c, i) = points.stress_old(c, i) + shear * points.strain_increment(c, i);
    points.wave_speed(i) = wave_speed;
  }
}

/// The plugin tables of a plugin that offers only the material laws `Laws`, in that order.
template <class... Laws>
const talus::sdk::PluginTables& material_plugin_tables() {
  static constexpr std::array<talus_material_kind, sizeof...(Laws)> kinds = {
      talus::sdk::material_kind<Laws>()...};
  static constexpr talus_material_factory factory = {sizeof(talus_material_factory), kinds.data(),
                                                     kinds.size()};
  static const talus::sdk::PluginTables tables{&factory, nullptr, nullptr, nullptr};
  return tables;
}

}  // namespace talus_test
