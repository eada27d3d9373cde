/* Talus plugin ABI, version 1.
 *
 * The only contract between the Talus core and a plugin. Plain C: structs of data and function
 * pointers. Every struct starts with `struct_size` and only ever grows by appending fields, so a
 * host can read a plugin built against an older minor version and vice versa.
 *
 * Compatibility rule: the plugin's ABI major must equal the host's; the plugin's minor must be
 * less than or equal to the host's.
 *
 * Block layout (structure of arrays): component c of item i of a block with leading dimension
 * ld is stored at p[c * ld + i]. A block holds n <= ld items; entries n..ld-1 are padding that
 * a kind may compute on but must not rely on.
 *
 * Voigt order everywhere: (xx, yy, zz, xy, yz, zx). Stresses are Cauchy stresses. Strain
 * increments carry engineering shear (2 * eps_xy), as in Abaqus VUMAT and LS-DYNA umat.
 * Deformation gradients are stored row-major: F_ij is component 3*i + j.
 *
 * Functions that compute (update, compute_forces, ...) must be reentrant: the core calls them
 * for different blocks from several threads at once. They return TALUS_STATUS_OK or an error
 * status and then write a NUL-terminated reason into the block's message buffer.
 */
#ifndef TALUS_ABI_H
#define TALUS_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TALUS_ABI_VERSION_MAJOR 1
#define TALUS_ABI_VERSION_MINOR 4

/* ABI history (minor versions only append; see the compatibility rule above):
 *   1.0  the first version.
 *   1.1  talus_host_api.get_curve_points (a load curve's tabulated points, for materials that
 *        interpolate a curve themselves); talus_element_block.element_alive (in) and
 *        element_failed (out), for element erosion. A reader of a struct checks struct_size
 *        before touching a field appended after 1.0: a field beyond struct_size is absent
 *        (NULL / zero).
 *   1.2  element families beyond solids (shells, beams, discrete elements): on
 *        talus_element_kind n_node_dofs (rotational degrees of freedom), vtk_cell_type, a section
 *        schema (n_section_cards, section_parameters, section_fields) and n_element_data; on
 *        talus_element_block angular_velocities, section_props and element_data. The material
 *        kinematics TALUS_KINEMATICS_ELONGATION (force from elongation, for discrete elements).
 *        TALUS_STATE_TENSOR (talus_state_flags): six consecutive state variables that the
 *        element rotates with the stress (a back stress, a viscous history stress);
 *        talus_element_kind.integration_points (points per element that follow the section, e.g.
 *        a shell's NIP).
 *        Also in 1.2: talus_element_kind.n_nodal_fields and accumulate_nodal, talus_element_block.
 *        nodal_fields: a nodal pass before the force pass, in which each element gives per-node
 *        contributions that the core sums per node over all blocks of the kind in a fixed order
 *        (the nodal volumes of the averaged nodal pressure tetrahedron).
 *   1.2: talus_material_block elongation, elongation_rate, reference_length (in) and stiffness,
 *        damping (out), the fields of TALUS_KINEMATICS_ELONGATION; talus_element_block
 *        nodal_masses (the assembled lumped nodal masses, for the stable step of discrete
 *        elements). A kind of that kinematics need not declare "density".
 *   1.3: contact kinds (talus.contact.v1): talus_contact_kind, talus_contact_block and the
 *        typed talus_contact_factory.kinds (the same pointer as before, now to
 *        talus_contact_kind; a 1.2 plugin exporting an empty contact table reads unchanged).
 *   1.3: injury criteria: talus_injury_factory.kinds points to talus_injury_kind entries; new
 *        structs talus_channel_role, talus_channel_history, talus_injury_result and
 *        talus_injury_evaluation (the TALUS_FACTORY_INJURY section below).
 *   1.4: kinds state what the core needs of them, so that the core looks up no parameter by
 *        its name: talus_material_kind.properties fills a talus_material_properties (the mass
 *        density, and the bulk modulus of the contact penalty stiffness) from the parameters;
 *        TALUS_PARAMETER_CONTACT_PENALTY_SCALE marks the contact parameter that *CONTROL_CONTACT
 *        SLSFAC sets. For a kind built against 1.0 to 1.3 (a struct_size without `properties`)
 *        the core keeps the contract of those versions: the density is the parameter named
 *        "density", the penalty scale the parameter named "SLSFAC", and the contact bulk modulus
 *        a parameter "K" or "BULK", else E / (3 (1 - 2 min(nu, 0.49))) from "E" (or "YM") and
 *        "nu" (or "PR"); a 1.3 material with none of these gets no contact (refused, naming it).
 * The versioning policy (what bumps the minor and what the major) is in docs/plugin_guide.md. */

/* The one symbol a plugin library exports. */
#define TALUS_PLUGIN_ENTRY_SYMBOL "talus_plugin_entry_v1"

/* Factory identifiers accepted by talus_plugin_entry::get_factory. */
#define TALUS_FACTORY_MATERIAL "talus.material.v1"
#define TALUS_FACTORY_ELEMENT "talus.element.v1"
#define TALUS_FACTORY_CONTACT "talus.contact.v1"
#define TALUS_FACTORY_INJURY "talus.injury.v1"

/* The largest leading dimension the core uses for blocks; kinds may size scratch arrays by it. */
#define TALUS_MAX_BLOCK_LENGTH 256

typedef enum talus_status {
  TALUS_STATUS_OK = 0,
  TALUS_STATUS_ERROR = 1,           /* a computation failed; the message says why */
  TALUS_STATUS_INVALID_INPUT = 2,   /* parameters or geometry the kind cannot work with */
  TALUS_STATUS_NEGATIVE_VOLUME = 3, /* an element turned inside out; failed_item says which */
} talus_status;

typedef enum talus_log_level {
  TALUS_LOG_DEBUG = 0,
  TALUS_LOG_INFO = 1,
  TALUS_LOG_WARNING = 2,
  TALUS_LOG_ERROR = 3,
} talus_log_level;

/* ---------------------------------------------------------------------------------------------
 * Host services, handed to a plugin's init(). Plugins never link against the core.
 */
typedef struct talus_host_api {
  uint32_t struct_size;
  uint32_t abi_version_major;
  uint32_t abi_version_minor;
  void* context; /* opaque, passed back to every service */
  /* Writes a message to the run log, attributed to the plugin. */
  void (*log)(void* context, talus_log_level level, const char* plugin_id, const char* message);
  /* Value of load curve `curve_id` at abscissa x; returns 0 and sets *found = 0 if unknown. */
  double (*evaluate_curve)(void* context, int64_t curve_id, double x, int* found);
  /* The model's unit system, e.g. "mm ms kg kN (stress GPa)". */
  const char* unit_system;
  /* ABI 1.1. The tabulated points of load curve `curve_id` as the deck defines them (scale
   * factors and offsets applied): *n_points abscissae (strictly increasing) and ordinates.
   * Returns 1 when the curve exists; 0, with *n_points = 0 and NULL arrays, when it does not or
   * when no run is going. The arrays stay valid and unchanged while the run lasts, so a kind may
   * look a curve up once per block call and interpolate itself; the lookup is safe from several
   * threads at once. evaluate_curve answers from the same curves (linear interpolation, end
   * values held outside the range). */
  int (*get_curve_points)(void* context, int64_t curve_id, const double** abscissae, const double** ordinates,
                          int64_t* n_points);
} talus_host_api;

/* ---------------------------------------------------------------------------------------------
 * Parameters and state variables are data, so the core can validate, document, override and
 * fit them without knowing the kind.
 */
enum talus_parameter_flags {
  TALUS_PARAMETER_REQUIRED = 1u << 0, /* no default: the deck must give it */
  TALUS_PARAMETER_FITTABLE = 1u << 1, /* calibration may vary it */
  TALUS_PARAMETER_INTEGER = 1u << 2,  /* value must be integral */
  TALUS_PARAMETER_CURVE = 1u << 3,    /* value is a load-curve id */
  TALUS_PARAMETER_ARRAY = 1u << 4,    /* one of a numbered family (e.g. MU1..MU8) */
  /* ABI 1.4, contact kinds: the penalty scale factor that *CONTROL_CONTACT SLSFAC sets for every
   * interface (at most one parameter of a kind carries it). */
  TALUS_PARAMETER_CONTACT_PENALTY_SCALE = 1u << 5,
};

typedef struct talus_parameter {
  uint32_t struct_size;
  const char* name;      /* stable identifier, used in paths materials/<id>/<name> */
  const char* doc;       /* required: what it is, in a sentence */
  const char* dimension; /* "stress", "density", "1/time", "length", "-" (dimensionless) ... */
  double default_value;  /* used when the field is blank, unless REQUIRED */
  double lower_bound;    /* inclusive; -HUGE_VAL for none */
  double upper_bound;    /* inclusive; +HUGE_VAL for none */
  uint32_t flags;        /* talus_parameter_flags */
} talus_parameter;

enum talus_state_flags {
  TALUS_STATE_OUTPUT = 1u << 0, /* written to field output by name */
  /* ABI 1.2. The first of six consecutive state variables holding a symmetric tensor in the
   * stress's Voigt order (xx, yy, zz, xy, yz, zx) with tensor (not engineering) shear, in the
   * current frame: a back stress, a viscous history stress. The element turns them with the
   * element's rotation over the step exactly as it turns stress_old, so the kind receives them
   * in the same frame as the old stress. The host refuses TENSOR on any of the five variables
   * that follow a TENSOR one, and on a variable with fewer than five after it. */
  TALUS_STATE_TENSOR = 1u << 1,
};

typedef struct talus_state_variable {
  uint32_t struct_size;
  const char* name;
  const char* doc;
  const char* dimension;
  double initial_value;
  uint32_t flags; /* talus_state_flags */
} talus_state_variable;

/* A keyword binding maps the fields of a card to parameter names, so the reader parses any
 * claimed card generically. A field named "id" is the card's identifier (MID, SECID ...); a
 * field with a NULL or empty name is read past and ignored. */
typedef struct talus_card_field {
  uint32_t card;         /* 0-based card (line) index within one record of the keyword */
  uint32_t width;        /* field width in characters in the small fixed format */
  const char* parameter; /* parameter name, "id", or NULL to skip */
} talus_card_field;

typedef struct talus_keyword_binding {
  uint32_t struct_size;
  const char* keyword; /* e.g. "*MAT_ELASTIC"; aliases are separate bindings ("*MAT_001") */
  const talus_card_field* fields;
  uint32_t n_fields;
} talus_keyword_binding;

/* ---------------------------------------------------------------------------------------------
 * Materials.
 */
enum talus_material_kinematics {
  /* Strain increment and rotated old stress in a co-rotational frame (hypoelastic laws). */
  TALUS_KINEMATICS_STRAIN_INCREMENT = 1u << 0,
  /* Total deformation gradient F (hyperelastic laws); stress is returned in the global frame. */
  TALUS_KINEMATICS_DEFORMATION_GRADIENT = 1u << 1,
  /* ABI 1.2. Force from elongation (springs, dampers, ligaments as discrete elements): one
   * "stress" component per point, the axial force (positive in tension), in stress_old/new
   * component 0 (components 1..5 are returned zero); the fields of talus_material_block that
   * carry elongation, rate, stiffness and damping are documented where they are declared. Such a
   * kind needs no "density" parameter: a discrete element carries no mass of its own. */
  TALUS_KINEMATICS_ELONGATION = 1u << 2,
};

typedef struct talus_material_block {
  uint32_t struct_size;
  int32_t n;  /* points in the block */
  int32_t ld; /* leading dimension of every array below */
  double time;
  double dt;
  const double* props;                /* the kind's parameters, in schema order */
  const double* strain_increment;     /* 6*ld, Voigt, engineering shear; may be NULL */
  const double* deformation_gradient; /* 9*ld, row-major; NULL unless requested */
  const double* relative_volume;      /* ld, V / V0 */
  const double* stress_old;           /* 6*ld, already rotated into the current frame */
  double* stress_new;                 /* 6*ld, out */
  const double* state_old;            /* n_state*ld */
  double* state_new;                  /* n_state*ld, out */
  double* wave_speed;                 /* ld, out: dilatational wave speed for the time step */
  /* ld, out: set nonzero where the point has failed (e.g. a failure strain is reached); the
   * element kind zero-fills it before the call. The status stays OK; the material may write the
   * reason for the failure into message (e.g. "effective plastic strain reached FAIL"), which the
   * core records with the deletion. */
  int32_t* failed;
  char* message; /* out: reason when the status is not OK, or why points failed */
  uint32_t message_capacity;
  int32_t* error_item; /* out: the point a non-OK status is about, or -1 */
  /* ABI 1.2, TALUS_KINEMATICS_ELONGATION only (NULL for the other kinematics, and wave_speed and
   * the strain fields are NULL for this one). Per point (ld each):
   *   elongation        delta = l - l0 + OFFSET at t(n+1): current minus initial length of the
   *                     element plus its *ELEMENT_DISCRETE offset (length; positive in tension);
   *   elongation_rate   d delta / dt at mid-step, (v2 - v1) . n with n the unit vector N1 -> N2
   *                     (velocity);
   *   reference_length  l0, the initial length N1-N2 (length), for laws written in strain;
   *   stiffness         out: the tangent stiffness dF/d delta (force/length), an upper bound of
   *                     the force's slope over the step, for the stable time step (>= 0);
   *   damping           out: dF/d(d delta/dt) (force*time/length), the viscous coefficient, for
   *                     the stable time step (>= 0).
   * The force returned is the material's own: the element applies the *ELEMENT_DISCRETE scale S
   * to it (and to stiffness and damping). */
  const double* elongation;
  const double* elongation_rate;
  const double* reference_length;
  double* stiffness;
  double* damping;
} talus_material_block;

/* ABI 1.4. What the core and contact need of a material, from its parameters (the reference
 * state): the kind computes it, so that the core never reads a parameter by its name. */
typedef struct talus_material_properties {
  uint32_t struct_size;
  /* Mass density in the reference configuration (mass/length^3), for the lumped masses; 0 for a
   * TALUS_KINEMATICS_ELONGATION kind (a discrete element carries no mass of its own). */
  double density;
  /* The bulk modulus K (stress) that the contact penalty stiffness of a segment on this material
   * takes (f K A^2 / V for a solid's face, f K A / max diagonal for a shell's). A law with a bulk
   * modulus among its parameters gives it; a law written with a Young's modulus E and Poisson's
   * ratio nu gives E / (3 (1 - 2 min(nu, 0.49))), a hyperelastic law the same with E = 2 G (1 + nu)
   * and G its small-strain shear modulus. 0: contact on this material is refused. */
  double contact_bulk_modulus;
} talus_material_properties;

typedef struct talus_material_kind {
  uint32_t struct_size;
  const char* name; /* unique across all loaded plugins, e.g. "elastic" */
  const char* doc;
  /* Before ABI 1.4 a kind other than TALUS_KINEMATICS_ELONGATION had to declare a parameter
   * "density" (dimension "density"); from 1.4 the density comes from `properties`. */
  const talus_parameter* parameters;
  uint32_t n_parameters;
  const talus_state_variable* state_variables;
  uint32_t n_state_variables;
  const talus_keyword_binding* keywords;
  uint32_t n_keywords;
  uint32_t kinematics; /* exactly one talus_material_kinematics bit */
  /* Optional: checks relations between parameters beyond their bounds. */
  int (*check_parameters)(const double* props, char* message, uint32_t message_capacity);
  int (*update)(const talus_material_block* block);
  /* ABI 1.4, required from 1.4 on: fills `properties` (whose struct_size the core sets) from the
   * kind's parameters `props`, which have passed their bounds and check_parameters. Returns
   * TALUS_STATUS_OK, or an error status with a reason in `message`. */
  int (*properties)(const double* props, talus_material_properties* properties, char* message,
                    uint32_t message_capacity);
} talus_material_kind;

typedef struct talus_material_factory {
  uint32_t struct_size;
  const talus_material_kind* kinds;
  uint32_t n_kinds;
} talus_material_factory;

/* ---------------------------------------------------------------------------------------------
 * Elements.
 */
typedef enum talus_hourglass_form {
  TALUS_HOURGLASS_VISCOUS = 0,   /* Flanagan-Belytschko viscous form */
  TALUS_HOURGLASS_STIFFNESS = 1, /* Flanagan-Belytschko stiffness form */
} talus_hourglass_form;

typedef struct talus_element_controls {
  uint32_t struct_size;
  int32_t hourglass_form;          /* talus_hourglass_form */
  double hourglass_coefficient;    /* QM; 0 switches hourglass control off */
  double bulk_viscosity_quadratic; /* Q1 (LS-DYNA *HOURGLASS Q1), default 1.5 */
  double bulk_viscosity_linear;    /* Q2 (LS-DYNA *HOURGLASS Q2), default 0.06 */
} talus_element_controls;

typedef struct talus_element_block {
  uint32_t struct_size;
  int32_t n;
  int32_t ld;
  int32_t n_nodes;              /* nodes per element */
  const int32_t* connectivity;  /* n_nodes*ld, indices into the node arrays */
  const double* coordinates[3]; /* current x(n+1) of all nodes, by component */
  const double* reference_coordinates[3];
  const double* velocities[3]; /* v(n+1/2) of all nodes */
  double time;                 /* t(n+1) */
  double dt;                   /* t(n+1) - t(n) */
  const talus_element_controls* controls;
  /* The block's material. */
  const talus_material_kind* material;
  const double* material_props;
  double density;           /* reference density of the material */
  const double* stress_old; /* 6*ld per integration point */
  double* stress_new;
  const double* material_state_old; /* n_state*ld per integration point */
  double* material_state_new;
  /* The kind's own per-element state (e.g. hourglass forces). */
  const double* element_state_old;
  double* element_state_new;
  /* Outputs. */
  double* forces;                     /* 3*n_nodes*ld: node a, component d at (3*a+d)*ld + e */
  double* stable_time_step;           /* ld */
  double* internal_energy_increment;  /* ld */
  double* hourglass_energy_increment; /* ld */
  double* volume;                     /* ld, current volume */
  int32_t* failed_item;               /* out: block index of the element that failed, or -1 */
  char* message;
  uint32_t message_capacity;
  /* Scratch memory owned by the core, one per thread, 64-byte aligned, of at least the size the
   * kind's workspace_size asked for; its contents are undefined on entry. */
  void* workspace;
  uint64_t workspace_size;
  /* ABI 1.1, erosion. ld, in: 0 for an element the core has deleted (eroded), nonzero while it
   * is alive; NULL means all are alive. A deleted element's nodes move freely: the kind must not
   * fail on its geometry (it may turn inside out) and gives it zero force, energy increments and
   * an infinite stable time step (the core enforces the zeros whatever the kind does). */
  const int32_t* element_alive;
  /* ld, out: the kind sets it nonzero where the element's material failed it this cycle, by the
   * kind's deletion policy (hex8, one integration point: when that point fails, as LS-DYNA does
   * for solids). The core zero-fills it before the call, deletes those elements after it, and
   * takes the reason from message (which the kind fills from the material's message while the
   * status stays OK). NULL from a host older than 1.1. */
  int32_t* element_failed;
  /* ABI 1.2, element families beyond solids. Angular velocities omega(n+1/2) of all nodes, by
   * global component; NULL unless the kind has 6 degrees of freedom per node (n_node_dofs). For
   * such a kind `forces` holds 6*n_nodes*ld values: node a, component d at (6*a + d)*ld + e, with
   * d = 0..2 the force and d = 3..5 the moment about the global axes. */
  const double* angular_velocities[3];
  /* The part's section, in the kind's section schema order (section_parameters); NULL when the
   * kind declares no section schema. */
  const double* section_props;
  /* n_element_data*ld values the element card gives beyond the nodes (see n_element_data); NULL
   * when the kind declares none. */
  const double* element_data;
  /* ABI 1.2, nodal fields (see talus_element_kind.accumulate_nodal). n_nodal_fields*n_nodes*ld,
   * in: field f at the element's node a at [(f * n_nodes + a) * ld + e], the sum at that node of
   * the contributions of every element of this kind (all blocks, deleted elements contributing
   * zero) at the current configuration x(n+1). NULL when the kind has no nodal fields. */
  const double* nodal_fields;
  /* ABI 1.2. The lumped mass of every node of the model (indexed like the coordinates), as
   * compute_mass of all blocks assembled it; discrete elements, which carry no mass of their own,
   * take their stable time step from it. NULL during compute_mass. */
  const double* nodal_masses;
} talus_element_block;

typedef struct talus_element_kind {
  uint32_t struct_size;
  const char* name;
  const char* doc;
  const char* element_keyword;         /* e.g. "*ELEMENT_SOLID" */
  const char* section_keyword;         /* e.g. "*SECTION_SOLID" */
  const int32_t* section_formulations; /* ELFORM values this kind answers to */
  uint32_t n_section_formulations;
  uint32_t n_nodes;
  uint32_t n_integration_points;
  const talus_state_variable* element_state;
  uint32_t n_element_state;
  uint32_t material_kinematics; /* bit mask of talus_material_kinematics the kind can provide */
  /* Lumped nodal masses (n_nodes*ld) of the block in its reference configuration. A kind with 6
   * degrees of freedom per node writes 2*n_nodes*ld values: the masses, then the nodal rotary
   * inertias (mass*length^2, one value per node, the same about every axis). */
  int (*compute_mass)(const talus_element_block* block, double* nodal_mass);
  /* Nodal forces, stresses, energies and stable time step at t(n+1). */
  int (*compute_forces)(const talus_element_block* block);
  /* Bytes of workspace compute_forces and compute_mass need for a block of leading dimension ld
   * with this material kind; NULL when none. */
  uint64_t (*workspace_size)(int32_t ld, const talus_material_kind* material);
  /* ABI 1.2. Degrees of freedom per node: 3 (translations; 0 reads as 3) or 6 (translations and
   * rotations: shells, beams). */
  uint32_t n_node_dofs;
  /* VTK cell type of the element in field output: 12 hexahedron, 10 tetrahedron, 9 quadrilateral,
   * 5 triangle, 3 line, 1 vertex; its first nodes (as many as the cell has) are written. 0: the
   * core picks by node count for a solid (8 hexahedron, 6 wedge, 4 tetrahedron). */
  uint32_t vtk_cell_type;
  /* Section schema, read through a binding like a material's: the section keyword's records have
   * n_section_cards lines (0 reads as 1) after the optional title; section_fields map their
   * fields (card 0 holds SECID as "id" and the formulation field, which the core reads to choose
   * the kind) to section_parameters, which the core validates (bounds, REQUIRED) and packs into
   * talus_element_block.section_props. */
  uint32_t n_section_cards;
  const talus_parameter* section_parameters;
  uint32_t n_section_parameters;
  const talus_card_field* section_fields;
  uint32_t n_section_fields;
  /* Values per element, beyond the nodes, that the element card gives, in the family's layout:
   *   *ELEMENT_SHELL:    THIC1..THIC4 (nodal thicknesses of _THICKNESS; 0 where the section's
   *                      apply), BETA                                                     (5)
   *   *ELEMENT_BEAM:     none (the orientation node N3 is the third node; N1 when not given)
   *   *ELEMENT_DISCRETE: S (scale factor on force, 1 when blank), OFFSET (initial elongation
   *                      offset, length)                                                  (2)
   * A kind declares how many of them it reads (at most the family's count). */
  uint32_t n_element_data;
  /* ABI 1.2. Integration points per element for a part with this section (section_props in the
   * schema order), when they follow the section (a shell's NIP through the thickness); NULL:
   * n_integration_points. It must not exceed n_integration_points, which is then the most the
   * kind ever uses. The block's stress holds 6 values per point (point p, component c at
   * (6*p + c)*ld + e) and its material state n_state per point (variable k of point p at
   * (n_state*p + k)*ld + e). */
  uint32_t (*integration_points)(const double* section_props);

  /* ABI 1.2. Fields the kind sums over the elements around each node (0: no nodal pass). Each
   * cycle, before any compute_forces, the core calls accumulate_nodal for every block of the kind
   * with the geometry at x(n+1) (coordinates, reference_coordinates, velocities, time, dt,
   * element_alive, workspace; no stress or state), which writes n_nodal_fields*n_nodes*ld
   * contributions: field f from the element's node a at [(f * n_nodes + a) * ld + e]. The core
   * zeroes those of deleted elements, sums them per node in a fixed order (bit-identical for any
   * thread count), and hands the sums back in talus_element_block.nodal_fields. Reentrant. */
  uint32_t n_nodal_fields;
  int (*accumulate_nodal)(const talus_element_block* block, double* per_element_node_contributions);
} talus_element_kind;

typedef struct talus_element_factory {
  uint32_t struct_size;
  const talus_element_kind* kinds;
  uint32_t n_kinds;
} talus_element_factory;

/* ---------------------------------------------------------------------------------------------
 * Contact (ABI 1.3). An interface (*CONTACT_... card) pairs slave nodes with master segments
 * (triangles and quadrilaterals: exterior faces of solids, shell faces, *SET_SEGMENT). The work
 * is split so that a kind is only a force law:
 *   the core   owns the surfaces, the search (spatial bucket sort of the master segments,
 *              re-sorted every few cycles, cost linear in the number of contact nodes), the
 *              candidate pairs, the persistent per-pair state, force assembly (in a fixed order:
 *              bit-identical for any thread count), histories, energies and the time step;
 *   the kind   for a block of candidate pairs, projects each slave node onto its segment
 *              (locate), then gives the penalty, damping and friction forces of the pairs the
 *              core kept (compute_forces), with the energy increments and a stable time step.
 * Each cycle at t(n+1), after the element forces:
 *   1. the core gathers, for every slave node, the master segments in its and the neighbouring
 *      buckets (candidate pairs), and calls locate on blocks of them;
 *   2. per slave node it keeps the one candidate whose projection lies on the segment (local
 *      coordinates inside, with a small tolerance) with the smallest |gap|; two-way interfaces
 *      (surface to surface) do this for both sides, each in turn as the slave side;
 *   3. it calls compute_forces on blocks of the kept pairs, with the pair state of that slave
 *      node in this interface (the state follows the slave node from segment to segment, so it
 *      is kept in global components), and scatters the forces: slave_force onto the slave
 *      node, segment_force onto the segment's nodes.
 * Arrays are SoA with leading dimension ld: component c of pair i at [c*ld + i]; segment node a
 * (0..3; a triangle repeats its third node as the fourth) component c at [(3*a + c)*ld + i].
 */
enum talus_contact_flags {
  TALUS_CONTACT_TWO_WAY = 1u << 0, /* both sides are slave in turn (surface to surface) */
  TALUS_CONTACT_SELF = 1u << 1,    /* one surface against itself (single surface) */
};

typedef struct talus_contact_block {
  uint32_t struct_size;
  int32_t n;           /* pairs in the block */
  int32_t ld;          /* leading dimension of every array below */
  double time;         /* t(n+1) */
  double dt;           /* t(n+1) - t(n) */
  const double* props; /* the interface's parameters, in the kind's schema order */
  /* Slave node of each pair, at t(n+1) (positions) and t(n+1/2) (velocities). */
  const double* slave_position; /* 3*ld */
  const double* slave_velocity; /* 3*ld */
  const double* slave_mass;     /* ld, lumped nodal mass */
  /* The slave node's own stiffness data, for the penalty of two-way interfaces and SOFT = 1:
   * bulk modulus K, area A and volume V of the slave side's element face at the node (for a
   * shell, V = A d with d its longer diagonal, so that K A^2 / V is the shell's K A / d), and the
   * shell half thickness (offset). */
  const double* slave_bulk_modulus;   /* ld, stress */
  const double* slave_face_area;      /* ld, area */
  const double* slave_element_volume; /* ld, volume; A d for shells (above) */
  const double* slave_thickness;      /* ld, length: half the shell thickness, 0 for solids */
  /* Master segment of each pair. */
  const int32_t* segment_n_nodes;       /* ld: 3 or 4 */
  const double* segment_position;       /* 12*ld, t(n+1) */
  const double* segment_velocity;       /* 12*ld, t(n+1/2) */
  const double* segment_mass;           /* 4*ld, lumped masses of its nodes */
  const double* segment_bulk_modulus;   /* ld, K of the element the segment is a face of */
  const double* segment_area;           /* ld, reference area A of the segment */
  const double* segment_element_volume; /* ld, V of that element; 0 for a shell face */
  const double* segment_max_diagonal;   /* ld, the shell segment's longest diagonal; 0 for solids */
  const double* segment_thickness;      /* ld, half the shell thickness (offset), 0 for solids */
  /* Written by locate, read by compute_forces: */
  double* local_coordinates; /* 2*ld: (xi, eta) of the projection, in [-1, 1]^2 on the segment,
                                node a at the corner of talus::sdk::quadrilateral_shape (node 0
                                at (-1, -1), 1 at (1, -1), 2 at (1, 1), 3 at (-1, 1)); a
                                triangle: the area coordinates (weights) of nodes 1 and 2, in
                                [0, 1]. The core's shell edge reach relies on this convention. */
  double* gap;               /* ld: signed distance along the segment's outward normal, less the
                                thickness offsets; negative = penetration. A shell segment
                                (max_diagonal > 0) is two-sided: the core turns locate's gap
                                and normal towards the side the node is on before compute_forces */
  double* normal;            /* 3*ld: the unit outward normal at the projection */
  /* Persistent per-pair state (the kind's pair_state schema), n_pair_state*ld: the core hands in
   * the values of the last cycle the slave node was in contact in this interface (the initial
   * values otherwise) and keeps what the kind writes. */
  const double* pair_state_old;
  double* pair_state_new;
  /* Outputs of compute_forces (the core zero-fills them): */
  double* slave_force;               /* 3*ld, on the slave node */
  double* segment_force;             /* 12*ld, on the segment's nodes */
  double* stable_time_step;          /* ld, a limit from the penalty stiffness; +inf for none */
  double* contact_energy_increment;  /* ld, work of the normal (penalty and damping) forces */
  double* friction_energy_increment; /* ld, energy dissipated by friction (>= 0) */
  int32_t* in_contact;               /* ld, nonzero where the pair carries a force */
  char* message;
  uint32_t message_capacity;
  int32_t* error_item; /* out: the pair a non-OK status is about, or -1 */
} talus_contact_block;

typedef struct talus_contact_kind {
  uint32_t struct_size;
  const char* name; /* unique across all loaded plugins, e.g. "penalty_node_to_surface" */
  const char* doc;
  /* The interface's parameters (SLSFAC, SFS, SFM, FS, FD, DC, VDC, SOFT, SOFSCL, ...). */
  const talus_parameter* parameters;
  uint32_t n_parameters;
  /* What the kind keeps per pair from cycle to cycle (e.g. the elastic tangential force of the
   * stick state, in global components). */
  const talus_state_variable* pair_state;
  uint32_t n_pair_state;
  /* The *CONTACT_... keywords it answers to (bindings with no fields): the core reads the card
   * layout all LS-DYNA automatic contacts share (SSID MSID SSTYP MSTYP ..., FS FD DC VC VDC ...,
   * SFS SFM SST MST ..., optional cards A and B), keeps the sides, BT, DT and BSORT, and gives
   * every other field to the kind's parameter of the same name; a field with no such parameter
   * that is not blank or its LS-DYNA default is refused by name. */
  const talus_keyword_binding* keywords;
  uint32_t n_keywords;
  uint32_t flags; /* talus_contact_flags */
  /* Optional: checks relations between parameters beyond their bounds. */
  int (*check_parameters)(const double* props, char* message, uint32_t message_capacity);
  /* Projects each pair's slave node onto its segment: local_coordinates, gap, normal. */
  int (*locate)(const talus_contact_block* block);
  /* Forces, energy increments and stable time step of the pairs (after locate). Reentrant. */
  int (*compute_forces)(const talus_contact_block* block);
} talus_contact_kind;

/* Contact factory (typed in 1.3; before, `kinds` was an untyped pointer with n_kinds = 0). */
typedef struct talus_contact_factory {
  uint32_t struct_size;
  const talus_contact_kind* kinds;
  uint32_t n_kinds;
} talus_contact_factory;

/* The injury factory: its table grows in ABI 1.x as those kinds arrive. A plugin may already
 * export it with n_kinds = 0; the core lists it. */
typedef struct talus_injury_factory {
  uint32_t struct_size;
  const void* kinds;
  uint32_t n_kinds;
} talus_injury_factory;

/* ---------------------------------------------------------------------------------------------
 * ABI 1.3. Injury criteria (TALUS_FACTORY_INJURY): talus_injury_factory.kinds points to n_kinds
 * talus_injury_kind, walked with the first one's struct_size as stride.
 *
 * A criterion asks for channels by role ("head.cg.acc", "knee.right.valgus"); whoever calls it
 * (a run, through the model's binding of roles to sensors, or `talus injury evaluate` on a stored
 * CSV) converts each channel from the units its source declares into the unit the role declares,
 * filters it with the role's SAE J211 CFC class (zero phase, end padded) and resamples it to one
 * uniform time grid shared by all roles. The criterion therefore computes in its declared units
 * and never converts units itself.
 *
 * Unit strings are products and quotients of symbols with integer powers, e.g. "g", "m/s^2",
 * "mm/ms^2", "N*m", "kN*mm", "deg", "rad", "mm", "-", "%". A role whose unit is "*" takes the
 * channel in the unit its source declares, unconverted (a generic kind whose coefficients the user
 * gives in the channel's unit, e.g. a risk curve); its history's unit then names the source's. */
enum talus_channel_role_flags {
  TALUS_ROLE_OPTIONAL = 1u << 0, /* the criterion works without it (n_components 0 when unbound) */
};

typedef struct talus_channel_role {
  uint32_t struct_size;
  const char* name;      /* e.g. "head.cg.acc" */
  const char* doc;       /* required: what the channel is, where it is measured */
  const char* dimension; /* "acceleration", "angle", "length", "force", "moment", "-" ... */
  const char* unit;      /* the unit the criterion receives, e.g. "g"; "*": the source's, unconverted */
  uint32_t n_components; /* 1 (a scalar channel) to 3 (x, y, z) */
  uint32_t cfc;          /* SAE J211 class 60, 180, 600 or 1000; 0 for unfiltered */
  /* Comma-separated column names an offline table is bound by when no binding is given, e.g.
   * "ax,ay,az" (the columns of a node history); NULL or empty: the role must be bound. */
  const char* default_columns;
  uint32_t flags; /* talus_channel_role_flags */
} talus_channel_role;

/* One role's history as the criterion receives it: read-only, converted, filtered, uniform. */
typedef struct talus_channel_history {
  uint32_t struct_size;
  const char* role;      /* the role's name */
  const char* unit;      /* the unit values are given in: the role's (the source's for "*") */
  uint32_t n_components; /* the role's, or 0 for an unbound optional role (values NULL) */
  uint32_t cfc;          /* the class applied (the role's, unless the caller overrode it) */
  const double* values;  /* component c at sample i: values[c * n_samples + i] */
} talus_channel_history;

#define TALUS_INJURY_NAME_CAPACITY 64
#define TALUS_INJURY_UNIT_CAPACITY 32
#define TALUS_INJURY_NOTE_CAPACITY 256
#define TALUS_INJURY_MAX_RISKS 16

/* One named result. The caller zero-fills the array and sets struct_size; the criterion fills
 * one entry per result and counts them in *n_results. Strings are NUL-terminated. */
typedef struct talus_injury_result {
  uint32_t struct_size;
  char name[TALUS_INJURY_NAME_CAPACITY]; /* e.g. "HIC15"; unique within one evaluation */
  char unit[TALUS_INJURY_UNIT_CAPACITY]; /* "-" for a dimensionless value */
  double value;
  int32_t has_window; /* nonzero when t1, t2 apply */
  double t1;          /* in the kind's time_unit; for an instant (peak, rupture) t1 == t2 */
  double t2;
  uint32_t n_risks;                                                    /* risks[0..n_risks) */
  char risk_names[TALUS_INJURY_MAX_RISKS][TALUS_INJURY_NAME_CAPACITY]; /* e.g. "AIS3+ lognormal" */
  double risk_probabilities[TALUS_INJURY_MAX_RISKS];                   /* in [0, 1] */
  char note[TALUS_INJURY_NOTE_CAPACITY]; /* which convention or curve family, a threshold ... */
} talus_injury_result;

typedef struct talus_injury_evaluation {
  uint32_t struct_size;
  const double* props;    /* the kind's parameters, in schema order, validated against bounds */
  int64_t n_samples;      /* samples of every history, >= 2 */
  double start_time;      /* of sample 0, in the kind's time_unit */
  double sample_interval; /* in the kind's time_unit */
  const talus_channel_history* histories; /* one per role, in the kind's role order */
  uint32_t n_histories;
  talus_injury_result* results; /* out: result_capacity entries, zero-filled, struct_size set */
  uint32_t result_capacity;     /* the kind's max_results */
  uint32_t* n_results;          /* out */
  char* message;                /* out: the reason when the status is not OK */
  uint32_t message_capacity;
} talus_injury_evaluation;

typedef struct talus_injury_kind {
  uint32_t struct_size;
  const char* name; /* unique across loaded plugins, e.g. "hic" */
  const char* doc;
  const talus_parameter* parameters; /* thresholds, windows, coefficients; may be empty */
  uint32_t n_parameters;
  const talus_channel_role* roles;
  uint32_t n_roles;
  const char* time_unit; /* the unit of start_time, sample_interval, t1 and t2, e.g. "s" or "ms" */
  uint32_t max_results;  /* the most results one evaluation writes */
  /* Optional: checks relations between parameters beyond their bounds. */
  int (*check_parameters)(const double* props, char* message, uint32_t message_capacity);
  /* Computes the results; reentrant, no state kept between calls. */
  int (*evaluate)(const talus_injury_evaluation* evaluation);
} talus_injury_kind;

/* ---------------------------------------------------------------------------------------------
 * The plugin descriptor returned by talus_plugin_entry_v1().
 */
typedef struct talus_plugin_entry {
  uint32_t struct_size;
  uint32_t abi_version_major;
  uint32_t abi_version_minor;
  const char* plugin_id;      /* reverse-DNS, e.g. "org.talus.materials.elastic" */
  const char* plugin_version; /* e.g. "1.0.0" */
  const char* build_tag;      /* compiler and build type, for the run record */
  /* Called once after loading; returns TALUS_STATUS_OK or writes a reason into message. */
  int (*init)(const talus_host_api* host, char* message, uint32_t message_capacity);
  void (*deinit)(void);
  /* Returns the factory table for an id such as TALUS_FACTORY_MATERIAL, or NULL. */
  const void* (*get_factory)(const char* factory_id);
} talus_plugin_entry;

typedef const talus_plugin_entry* (*talus_plugin_entry_function)(void);

#ifdef __cplusplus
}
#endif

#endif /* TALUS_ABI_H */
