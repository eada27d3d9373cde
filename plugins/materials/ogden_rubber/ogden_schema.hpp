// The parameter, state and card tables of the Ogden rubber kind (LS-DYNA 077_O), written out from
// the card layout and kept apart so that the law in ogden_rubber.cpp reads on its own.
//
// *MAT_OGDEN_RUBBER, N = 0 form (10-wide fields):
//   card 1  MID RO PR N NV G SIGF REF
//   card 2  MU1 ... MU8
//   card 3  ALPHA1 ... ALPHA8
//   cards 4-9 (optional, one per Prony term)  GI BETAI VFLAG (VFLAG read from the first only)
// (field names and order as in the LS-DYNA keyword database behind ansys/pydyna's generated
// keyword class Mat077O: its repeated viscoelastic card is GI BETAI VFLAG, no GJ or SIGFJ).
#pragma once

#include <talus/sdk/material.hpp>

namespace talus::materials::ogden {

using talus::sdk::field;
using talus::sdk::no_lower_bound;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;
using talus::sdk::state_variable;

inline constexpr int max_terms = 8;
inline constexpr int max_prony_terms = 6;

/// Parameter indices, in schema order.
enum Parameter : int {
  density = 0,
  poisson_ratio,
  curve_fit_terms,
  fitted_prony_terms,
  frictional_modulus,
  frictional_limit,
  reference_geometry,
  first_mu,
  first_alpha = first_mu + max_terms,
  first_prony_modulus = first_alpha + max_terms,
  first_prony_decay = first_prony_modulus + max_prony_terms,
  viscoelastic_flag = first_prony_decay + max_prony_terms,
  n_parameters
};

/// State indices: the isochoric Green strain of the last step (6), then 6 components per Prony term.
enum State : int { first_green_strain = 0, first_prony_stress = 6, n_state = 6 + 6 * max_prony_terms };

inline constexpr std::array<talus_parameter, n_parameters> parameters = {
    required_parameter("density", "Mass density in the reference configuration", "density",
                       {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
    parameter("nu", "Poisson's ratio, sets the bulk modulus from the initial shear modulus", "-", 0.495,
              {0.0, 0.49999}, TALUS_PARAMETER_FITTABLE),
    parameter("N",
              "Number of Ogden terms to fit to a curve; curve fitting is not supported, must be 0 (give "
              "MU1..MU8, ALPHA1..ALPHA8)",
              "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
    parameter("NV", "Number of Prony terms to fit (used only with N > 0); read and ignored", "-", 6.0,
              {0.0, 12.0}, TALUS_PARAMETER_INTEGER),
    parameter("G", "Shear modulus of the frictional damping; frictional damping is not supported, must be 0",
              "stress", 0.0, {0.0, 0.0}),
    parameter("SIGF",
              "Limit stress of the frictional damping; frictional damping is not supported, must be 0",
              "stress", 0.0, {0.0, 0.0}),
    parameter("REF", "Reference geometry from *INITIAL_FOAM_REFERENCE_GEOMETRY; not supported, must be 0",
              "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
    // The first term is required: an Ogden solid needs at least one (check_parameters also wants
    // a positive initial shear modulus).
    required_parameter("MU1", "Ogden modulus mu_1 of term 1", "stress", {no_lower_bound, no_upper_bound},
                       TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU2", "Ogden modulus mu_2 of term 2", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU3", "Ogden modulus mu_3 of term 3", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU4", "Ogden modulus mu_4 of term 4", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU5", "Ogden modulus mu_5 of term 5", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU6", "Ogden modulus mu_6 of term 6", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU7", "Ogden modulus mu_7 of term 7", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("MU8", "Ogden modulus mu_8 of term 8", "stress", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    required_parameter("ALPHA1", "Ogden exponent alpha_1 of term 1", "-", {no_lower_bound, no_upper_bound},
                       TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA2", "Ogden exponent alpha_2 of term 2", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA3", "Ogden exponent alpha_3 of term 3", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA4", "Ogden exponent alpha_4 of term 4", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA5", "Ogden exponent alpha_5 of term 5", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA6", "Ogden exponent alpha_6 of term 6", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA7", "Ogden exponent alpha_7 of term 7", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("ALPHA8", "Ogden exponent alpha_8 of term 8", "-", 0.0, {no_lower_bound, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI1", "Prony shear relaxation modulus G_1", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI2", "Prony shear relaxation modulus G_2", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI3", "Prony shear relaxation modulus G_3", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI4", "Prony shear relaxation modulus G_4", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI5", "Prony shear relaxation modulus G_5", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("GI6", "Prony shear relaxation modulus G_6", "stress", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI1", "Prony decay constant beta_1", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI2", "Prony decay constant beta_2", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI3", "Prony decay constant beta_3", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI4", "Prony decay constant beta_4", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI5", "Prony decay constant beta_5", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("BETAI6", "Prony decay constant beta_6", "1/time", 0.0, {0.0, no_upper_bound},
              TALUS_PARAMETER_FITTABLE | TALUS_PARAMETER_ARRAY),
    parameter("VFLAG", "Viscoelastic formulation flag; only 0 (standard) is supported", "-", 0.0, {0.0, 0.0},
              TALUS_PARAMETER_INTEGER)};

inline constexpr std::array<talus_state_variable, n_state> state_variables = {
    state_variable("isochoric_green_strain_xx", "Isochoric Green strain of the last step, xx", "-"),
    state_variable("isochoric_green_strain_yy", "Isochoric Green strain of the last step, yy", "-"),
    state_variable("isochoric_green_strain_zz", "Isochoric Green strain of the last step, zz", "-"),
    state_variable("isochoric_green_strain_xy", "Isochoric Green strain of the last step, xy", "-"),
    state_variable("isochoric_green_strain_yz", "Isochoric Green strain of the last step, yz", "-"),
    state_variable("isochoric_green_strain_zx", "Isochoric Green strain of the last step, zx", "-"),
    state_variable("prony_stress_1_xx", "Second Piola-Kirchhoff stress of Prony term 1, xx", "stress"),
    state_variable("prony_stress_1_yy", "Second Piola-Kirchhoff stress of Prony term 1, yy", "stress"),
    state_variable("prony_stress_1_zz", "Second Piola-Kirchhoff stress of Prony term 1, zz", "stress"),
    state_variable("prony_stress_1_xy", "Second Piola-Kirchhoff stress of Prony term 1, xy", "stress"),
    state_variable("prony_stress_1_yz", "Second Piola-Kirchhoff stress of Prony term 1, yz", "stress"),
    state_variable("prony_stress_1_zx", "Second Piola-Kirchhoff stress of Prony term 1, zx", "stress"),
    state_variable("prony_stress_2_xx", "Second Piola-Kirchhoff stress of Prony term 2, xx", "stress"),
    state_variable("prony_stress_2_yy", "Second Piola-Kirchhoff stress of Prony term 2, yy", "stress"),
    state_variable("prony_stress_2_zz", "Second Piola-Kirchhoff stress of Prony term 2, zz", "stress"),
    state_variable("prony_stress_2_xy", "Second Piola-Kirchhoff stress of Prony term 2, xy", "stress"),
    state_variable("prony_stress_2_yz", "Second Piola-Kirchhoff stress of Prony term 2, yz", "stress"),
    state_variable("prony_stress_2_zx", "Second Piola-Kirchhoff stress of Prony term 2, zx", "stress"),
    state_variable("prony_stress_3_xx", "Second Piola-Kirchhoff stress of Prony term 3, xx", "stress"),
    state_variable("prony_stress_3_yy", "Second Piola-Kirchhoff stress of Prony term 3, yy", "stress"),
    state_variable("prony_stress_3_zz", "Second Piola-Kirchhoff stress of Prony term 3, zz", "stress"),
    state_variable("prony_stress_3_xy", "Second Piola-Kirchhoff stress of Prony term 3, xy", "stress"),
    state_variable("prony_stress_3_yz", "Second Piola-Kirchhoff stress of Prony term 3, yz", "stress"),
    state_variable("prony_stress_3_zx", "Second Piola-Kirchhoff stress of Prony term 3, zx", "stress"),
    state_variable("prony_stress_4_xx", "Second Piola-Kirchhoff stress of Prony term 4, xx", "stress"),
    state_variable("prony_stress_4_yy", "Second Piola-Kirchhoff stress of Prony term 4, yy", "stress"),
    state_variable("prony_stress_4_zz", "Second Piola-Kirchhoff stress of Prony term 4, zz", "stress"),
    state_variable("prony_stress_4_xy", "Second Piola-Kirchhoff stress of Prony term 4, xy", "stress"),
    state_variable("prony_stress_4_yz", "Second Piola-Kirchhoff stress of Prony term 4, yz", "stress"),
    state_variable("prony_stress_4_zx", "Second Piola-Kirchhoff stress of Prony term 4, zx", "stress"),
    state_variable("prony_stress_5_xx", "Second Piola-Kirchhoff stress of Prony term 5, xx", "stress"),
    state_variable("prony_stress_5_yy", "Second Piola-Kirchhoff stress of Prony term 5, yy", "stress"),
    state_variable("prony_stress_5_zz", "Second Piola-Kirchhoff stress of Prony term 5, zz", "stress"),
    state_variable("prony_stress_5_xy", "Second Piola-Kirchhoff stress of Prony term 5, xy", "stress"),
    state_variable("prony_stress_5_yz", "Second Piola-Kirchhoff stress of Prony term 5, yz", "stress"),
    state_variable("prony_stress_5_zx", "Second Piola-Kirchhoff stress of Prony term 5, zx", "stress"),
    state_variable("prony_stress_6_xx", "Second Piola-Kirchhoff stress of Prony term 6, xx", "stress"),
    state_variable("prony_stress_6_yy", "Second Piola-Kirchhoff stress of Prony term 6, yy", "stress"),
    state_variable("prony_stress_6_zz", "Second Piola-Kirchhoff stress of Prony term 6, zz", "stress"),
    state_variable("prony_stress_6_xy", "Second Piola-Kirchhoff stress of Prony term 6, xy", "stress"),
    state_variable("prony_stress_6_yz", "Second Piola-Kirchhoff stress of Prony term 6, yz", "stress"),
    state_variable("prony_stress_6_zx", "Second Piola-Kirchhoff stress of Prony term 6, zx", "stress")};

// Field 3 of the later viscoelastic cards (their copy of VFLAG) is read past: the flag is read once.
inline constexpr std::array<talus_card_field, 42> card_fields = {
    field(0, 10, "id"),     field(0, 10, "density"), field(0, 10, "nu"),     field(0, 10, "N"),
    field(0, 10, "NV"),     field(0, 10, "G"),       field(0, 10, "SIGF"),   field(0, 10, "REF"),
    field(1, 10, "MU1"),    field(1, 10, "MU2"),     field(1, 10, "MU3"),    field(1, 10, "MU4"),
    field(1, 10, "MU5"),    field(1, 10, "MU6"),     field(1, 10, "MU7"),    field(1, 10, "MU8"),
    field(2, 10, "ALPHA1"), field(2, 10, "ALPHA2"),  field(2, 10, "ALPHA3"), field(2, 10, "ALPHA4"),
    field(2, 10, "ALPHA5"), field(2, 10, "ALPHA6"),  field(2, 10, "ALPHA7"), field(2, 10, "ALPHA8"),
    field(3, 10, "GI1"),    field(3, 10, "BETAI1"),  field(3, 10, "VFLAG"),  field(4, 10, "GI2"),
    field(4, 10, "BETAI2"), field(4, 10, nullptr),   field(5, 10, "GI3"),    field(5, 10, "BETAI3"),
    field(5, 10, nullptr),  field(6, 10, "GI4"),     field(6, 10, "BETAI4"), field(6, 10, nullptr),
    field(7, 10, "GI5"),    field(7, 10, "BETAI5"),  field(7, 10, nullptr),  field(8, 10, "GI6"),
    field(8, 10, "BETAI6"), field(8, 10, nullptr)};

}  // namespace talus::materials::ogden
