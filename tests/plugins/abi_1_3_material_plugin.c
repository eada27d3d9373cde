/* A material plugin built against the previous minor version of the ABI, 1.3 (the frozen header
 * in abi_1_3/talus/abi.h), in plain C, as a third party's plugin of that time was: its kind
 * struct ends at `update` (no `properties`), and its density is the parameter named "density".
 * The host of ABI 1.4 must load it and run it, and refuse contact on its parts by name.
 *
 * The law: isotropic linear hypoelasticity in bulk and shear moduli, sigma += (K - 2G/3) tr(de) I
 * + 2 G de (engineering shear: tau += G gamma), wave speed sqrt((K + 4G/3) / rho).
 * Card *MAT_TEST_ABI_1_3: MID RO K G. */
#include <talus/abi.h>

#include <math.h>
#include <stddef.h>

#if TALUS_ABI_VERSION_MAJOR != 1 || TALUS_ABI_VERSION_MINOR != 3
#error "this plugin must be built against the frozen ABI 1.3 header"
#endif

static const talus_parameter parameters[3] = {
    {sizeof(talus_parameter), "density", "Mass density in the reference configuration", "density", 0.0, 0.0,
     HUGE_VAL, TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "bulk_modulus", "Bulk modulus K", "stress", 0.0, 0.0, HUGE_VAL,
     TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "shear_modulus", "Shear modulus G", "stress", 0.0, 0.0, HUGE_VAL,
     TALUS_PARAMETER_REQUIRED}};

static const talus_card_field card_fields[4] = {
    {0, 10, "id"}, {0, 10, "density"}, {0, 10, "bulk_modulus"}, {0, 10, "shear_modulus"}};

static const talus_keyword_binding keywords[1] = {
    {sizeof(talus_keyword_binding), "*MAT_TEST_ABI_1_3", card_fields, 4}};

static int update(const talus_material_block* block) {
  const double rho = block->props[0], bulk = block->props[1], shear = block->props[2];
  const double lame_lambda = bulk - 2.0 * shear / 3.0;
  const double wave_speed = sqrt((bulk + 4.0 * shear / 3.0) / rho);
  const int ld = block->ld;
  for (int i = 0; i < block->n; ++i) {
    const double* de = block->strain_increment;
    const double volumetric = de[0 * ld + i] + de[1 * ld + i] + de[2 * ld + i];
    for (int c = 0; c < 3; ++c)
      block->stress_new[c * ld + i] =
          block->stress_old[c * ld + i] + lame_lambda * volumetric + 2.0 * shear * de[c * ld + i];
    for (int c = 3; c < 6; ++c)
      block->stress_new[c * ld + i] = block->stress_old[c * ld + i] + shear * de[c * ld + i];
    block->wave_speed[i] = wave_speed;
  }
  return TALUS_STATUS_OK;
}

static const talus_material_kind kinds[1] = {
    {sizeof(talus_material_kind), "test_abi_1_3_linear",
     "Linear hypoelastic test law of a plugin built against ABI 1.3.", parameters, 3, NULL, 0, keywords, 1,
     TALUS_KINEMATICS_STRAIN_INCREMENT, NULL, update}};

static const talus_material_factory factory = {sizeof(talus_material_factory), kinds, 1};

static int init(const talus_host_api* host, char* message, uint32_t capacity) {
  (void)host;
  (void)message;
  (void)capacity;
  return TALUS_STATUS_OK;
}

static void deinit(void) {}

static const void* get_factory(const char* factory_id) {
  const char* wanted = TALUS_FACTORY_MATERIAL;
  for (size_t c = 0;; ++c) {
    if (factory_id[c] != wanted[c]) return NULL;
    if (wanted[c] == '\0') return &factory;
  }
}

static const talus_plugin_entry entry = {sizeof(talus_plugin_entry),
                                         TALUS_ABI_VERSION_MAJOR,
                                         TALUS_ABI_VERSION_MINOR,
                                         "org.talus.tests.abi_1_3_material",
                                         "1.0.0",
                                         "C, frozen ABI 1.3 header",
                                         init,
                                         deinit,
                                         get_factory};

__attribute__((visibility("default"))) const talus_plugin_entry* talus_plugin_entry_v1(void) {
  return &entry;
}
