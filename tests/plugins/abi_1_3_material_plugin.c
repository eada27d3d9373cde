/* A material plugin built against the previous minor version of the ABI, 1.3 (the frozen header
 * in abi_1_3/talus/abi.h), in plain C, as a third party's plugin of that time was: its kind
 * structs end at `update` (no `properties`), and its density is the parameter named "density".
 * The host of ABI 1.4 must load and run both of its kinds (two, so that a host stepping through
 * the table with its own, longer struct would misread the second), and take their contact bulk
 * modulus by the names 1.3 knew: none for the first (its moduli are named bulk_modulus and
 * shear_modulus, so contact on it is refused, naming it), E / (3 (1 - 2 min(nu, 0.49))) for the
 * second.
 *
 * The law of both: isotropic linear hypoelasticity, sigma += lambda tr(de) I + 2 G de (engineering
 * shear: tau += G gamma), wave speed sqrt((lambda + 2 G) / rho).
 * Cards *MAT_TEST_ABI_1_3: MID RO K G, and *MAT_TEST_ABI_1_3_YOUNG: MID RO E PR.
 *
 * Built a second time with TALUS_TEST_WITHOUT_DENSITY, the first kind names its density
 * "mass_density": 1.3 took the density by the name "density" only, so the loader must refuse it. */
#include <talus/abi.h>

#include <math.h>
#include <stddef.h>

#if TALUS_ABI_VERSION_MAJOR != 1 || TALUS_ABI_VERSION_MINOR != 3
#error "this plugin must be built against the frozen ABI 1.3 header"
#endif

#ifdef TALUS_TEST_WITHOUT_DENSITY
#define FIRST_DENSITY_NAME "mass_density"
#define PLUGIN_ID "org.talus.tests.abi_1_3_without_density"
#else
#define FIRST_DENSITY_NAME "density"
#define PLUGIN_ID "org.talus.tests.abi_1_3_material"
#endif

static const talus_parameter parameters[3] = {
    {sizeof(talus_parameter), FIRST_DENSITY_NAME, "Mass density in the reference configuration", "density",
     0.0, 0.0, HUGE_VAL, TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "bulk_modulus", "Bulk modulus K", "stress", 0.0, 0.0, HUGE_VAL,
     TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "shear_modulus", "Shear modulus G", "stress", 0.0, 0.0, HUGE_VAL,
     TALUS_PARAMETER_REQUIRED}};
static const talus_parameter young_parameters[3] = {
    {sizeof(talus_parameter), "density", "Mass density in the reference configuration", "density", 0.0, 0.0,
     HUGE_VAL, TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "E", "Young's modulus", "stress", 0.0, 0.0, HUGE_VAL, TALUS_PARAMETER_REQUIRED},
    {sizeof(talus_parameter), "nu", "Poisson's ratio", "-", 0.0, -0.999, 0.4999, 0}};

static const talus_card_field card_fields[4] = {
    {0, 10, "id"}, {0, 10, FIRST_DENSITY_NAME}, {0, 10, "bulk_modulus"}, {0, 10, "shear_modulus"}};
static const talus_card_field young_card_fields[4] = {
    {0, 10, "id"}, {0, 10, "density"}, {0, 10, "E"}, {0, 10, "nu"}};

static const talus_keyword_binding keywords[1] = {
    {sizeof(talus_keyword_binding), "*MAT_TEST_ABI_1_3", card_fields, 4}};
static const talus_keyword_binding young_keywords[1] = {
    {sizeof(talus_keyword_binding), "*MAT_TEST_ABI_1_3_YOUNG", young_card_fields, 4}};

static void hooke(const talus_material_block* block, double rho, double lame_lambda, double shear) {
  const double wave_speed = sqrt((lame_lambda + 2.0 * shear) / rho);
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
}

static int update(const talus_material_block* block) {
  const double bulk = block->props[1], shear = block->props[2];
  hooke(block, block->props[0], bulk - 2.0 * shear / 3.0, shear);
  return TALUS_STATUS_OK;
}

static int update_young(const talus_material_block* block) {
  const double e = block->props[1], nu = block->props[2];
  hooke(block, block->props[0], e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu)));
  return TALUS_STATUS_OK;
}

static const talus_material_kind kinds[2] = {
    {sizeof(talus_material_kind), "test_abi_1_3_linear",
     "Linear hypoelastic test law of a plugin built against ABI 1.3, in bulk and shear moduli.", parameters,
     3, NULL, 0, keywords, 1, TALUS_KINEMATICS_STRAIN_INCREMENT, NULL, update},
    {sizeof(talus_material_kind), "test_abi_1_3_young",
     "Linear hypoelastic test law of a plugin built against ABI 1.3, in E and nu.", young_parameters, 3, NULL,
     0, young_keywords, 1, TALUS_KINEMATICS_STRAIN_INCREMENT, NULL, update_young}};

static const talus_material_factory factory = {sizeof(talus_material_factory), kinds, 2};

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
                                         PLUGIN_ID,
                                         "1.0.0",
                                         "C, frozen ABI 1.3 header",
                                         init,
                                         deinit,
                                         get_factory};

__attribute__((visibility("default"))) const talus_plugin_entry* talus_plugin_entry_v1(void) {
  return &entry;
}
