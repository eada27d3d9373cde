// What the core and contact need of a material (the mass density, the bulk modulus of the contact
// penalty stiffness), asked of its kind through the ABI (talus_material_kind::properties, 1.4).
//
// A kind built against ABI 1.0 to 1.3 has no `properties` (the host zero-extends its struct):
// for it the core keeps the contract of those versions, the one place where it still reads a
// parameter by its name. The density is the parameter "density" (a force-elongation kind may
// lack it: 0); such a kind states no contact bulk modulus, so contact on its parts is refused.
#include <talus/model.hpp>

#include <string>

namespace talus {

namespace {

/// The ABI 1.0 to 1.3 contract: the density is the parameter named "density".
talus_material_properties properties_before_abi_1_4(const MaterialDefinition& material) {
  talus_material_properties properties{};
  properties.struct_size = sizeof(talus_material_properties);
  const int density = material.parameter_index("density");
  properties.density = density >= 0 ? material.props[static_cast<size_t>(density)] : 0.0;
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
