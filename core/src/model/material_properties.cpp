// What the core and contact need of a material (the mass density, the bulk modulus of the contact
// penalty stiffness), asked of its kind through the ABI (talus_material_kind::properties, 1.4).
//
// A kind built against ABI 1.0 to 1.3 has no `properties` (the host zero-extends its struct):
// for it the core keeps the contract of those versions, the one place where it still reads a
// kind's parameters by their names. The density is the parameter "density" (a force-elongation
// kind may lack it: 0). The contact bulk modulus is its parameter "K" or "BULK", else
// E / (3 (1 - 2 min(nu, 0.49))) from "E" (or "YM") and "nu" (or "PR"), else none (contact on its
// parts is then refused, naming the kind).
#include <talus/model.hpp>

#include <algorithm>
#include <string>

namespace talus {

namespace {

/// The ABI 1.0 to 1.3 contract, by parameter names.
talus_material_properties properties_before_abi_1_4(const MaterialDefinition& material) {
  const auto value = [&material](const char* name, const char* alternative) -> const double* {
    int k = material.parameter_index(name);
    if (k < 0 && alternative != nullptr) k = material.parameter_index(alternative);
    return k >= 0 ? &material.props[static_cast<size_t>(k)] : nullptr;
  };
  talus_material_properties properties{};
  properties.struct_size = sizeof(talus_material_properties);
  if (const double* density = value("density", nullptr)) properties.density = *density;
  if (const double* bulk = value("K", "BULK")) {
    properties.contact_bulk_modulus = *bulk;
  } else if (const double* youngs = value("E", "YM"), *poisson = value("nu", "PR"); youngs && poisson) {
    properties.contact_bulk_modulus = *youngs / (3.0 * (1.0 - 2.0 * std::min(*poisson, 0.49)));
  }
  return properties;
}

}  // namespace

talus_material_properties MaterialDefinition::properties() const {
  if (kind->properties == nullptr) return properties_before_abi_1_4(*this);
  talus_material_properties properties{};
  properties.struct_size = sizeof(talus_material_properties);
  char message[512] = {0};
  if (kind->properties(props.data(), &properties, message, sizeof(message)) != TALUS_STATUS_OK)
    throw InputError(location, "material " + std::to_string(id) + " (" + kind->name +
                                   "): its properties cannot be computed: " + message);
  return properties;
}

}  // namespace talus
