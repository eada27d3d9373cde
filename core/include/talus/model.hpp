// The data model: what a deck describes, in the core's own terms, before a run starts.
//
// Nodes are structure-of-arrays. Elements are kept as read; the solver groups them into
// blocks by (part, element kind, material). All quantities are in the deck's consistent unit
// system (default mm, ms, kg, kN; stress GPa).
#pragma once

#include <talus/abi.h>
#include <talus/coordinate_systems.hpp>
#include <talus/curve.hpp>
#include <talus/error.hpp>
#include <talus/rigid_body_model.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace talus {

class PluginRegistry;

/// Nodes as structure of arrays; index i is the node's position in the arrays, not its id.
struct NodeArrays {
  std::vector<int64_t> ids;
  std::array<std::vector<double>, 3> reference;  ///< coordinates at t = 0
  std::array<std::vector<double>, 3> initial_velocity;
  std::unordered_map<int64_t, int32_t> index_of_id;

  size_t size() const { return ids.size(); }
  /// Index of a node id; throws InputError at `where` if there is no such node.
  int32_t index(int64_t id, const SourceLocation& where) const;
};

struct MaterialDefinition {
  int64_t id = 0;
  std::string title;
  std::string keyword;
  const talus_material_kind* kind = nullptr;
  std::vector<double> props;  ///< in the kind's schema order
  SourceLocation location;
  /// Where each parameter was read (schema order); line 0 where the default was taken.
  std::vector<SourceLocation> parameter_locations;
  /// Index of a parameter by name in the kind's schema, or -1 (for overrides by parameter path
  /// and card fields; the core's own needs go through properties()).
  int parameter_index(const std::string& name) const;
  /// What the core and contact need of the material (talus_material_properties), as its kind
  /// computes it from `props` (material_properties.cpp). Throws InputError at the material's card
  /// when the kind refuses its parameters.
  talus_material_properties properties() const;
  double density() const { return properties().density; }
};

struct SectionDefinition {
  int64_t id = 0;
  std::string keyword;  ///< "*SECTION_SOLID"
  int formulation = 1;  ///< ELFORM (DRO for *SECTION_DISCRETE)
  SourceLocation location;
  /// The element kind the section's keyword and formulation select, when the section was read
  /// through that kind's section schema (every section but *SECTION_SOLID); null otherwise.
  const talus_element_kind* kind = nullptr;
  std::vector<double> props;  ///< in the kind's section schema order
};

struct HourglassDefinition {
  int64_t id = 0;
  int type = 0;                           ///< IHQ; 0 = default
  double coefficient = 0.1;               ///< QM
  double bulk_viscosity_quadratic = 1.5;  ///< Q1
  double bulk_viscosity_linear = 0.06;    ///< Q2
};

struct PartDefinition {
  int64_t id = 0;
  std::string title;
  int64_t section_id = 0;
  int64_t material_id = 0;
  int64_t hourglass_id = 0;
  SourceLocation location;
};

/// Elements of one keyword family (e.g. *ELEMENT_SOLID), as read.
struct ElementDefinition {
  int64_t id = 0;
  int64_t part_id = 0;
  std::vector<int64_t> node_ids;
  SourceLocation location;
  /// Values beyond the nodes, in the family's layout (talus_element_kind.n_element_data).
  std::vector<double> data;
};

/// An element keyword family and the number of values per element its cards give beyond the
/// nodes (the layouts are listed at talus_element_kind.n_element_data).
struct ElementFamily {
  const char* element_keyword;  ///< "*ELEMENT_SHELL"
  const char* section_keyword;  ///< "*SECTION_SHELL"
  size_t n_data;
};

/// The families Talus reads: solids, shells, beams, discrete elements.
const std::vector<ElementFamily>& element_families();
/// The family whose section keyword this is, or null.
const ElementFamily* family_of_section(const std::string& section_keyword);

struct NodeSet {
  int64_t id = 0;
  std::string title;
  std::vector<int64_t> node_ids;
};

/// *SET_SEGMENT: quadrilaterals (N1 N2 N3 N4) and triangles (N4 = N3), as node ids, ordered
/// counter-clockwise seen from the side the contact is on.
struct SegmentSet {
  int64_t id = 0;
  std::string title;
  std::vector<std::array<int64_t, 4>> segments;
  SourceLocation location;
};

struct PartSet {
  int64_t id = 0;
  std::string title;
  std::vector<int64_t> part_ids;
};

/// Fixed degrees of freedom of one node: translations, and rotations (which only nodes of
/// shells and beams carry; elsewhere they are ignored).
struct NodalConstraint {
  int32_t node = 0;
  std::array<bool, 3> fixed{};
  std::array<bool, 3> fixed_rotation{};
};

/// Initial angular velocity (rad per time, global axes) of a node of shells or beams.
struct InitialSpin {
  int32_t node = 0;
  std::array<double, 3> rate{};
};

/// Prescribed nodal motion in one global direction by a curve (VAD 0 velocity, 1 acceleration,
/// 2 displacement).
struct PrescribedMotion {
  int32_t node = 0;
  int direction = 0;  ///< 0 x, 1 y, 2 z
  int kind = 0;       ///< VAD
  int64_t curve_id = 0;
  double scale = 1.0;
  double birth = 0.0;
  double death = 1e28;
  SourceLocation location;
};

/// Body acceleration (gravity) in one direction: nodal force -m * scale * curve(t).
struct BodyLoad {
  int direction = 2;
  int64_t curve_id = 0;
  double scale = 1.0;
};

struct Controls {
  double end_time = 0.0;                  ///< ENDTIM
  int64_t end_cycle = 0;                  ///< ENDCYC, 0 = none
  double time_step_scale = 0.9;           ///< TSSFAC
  double minimum_time_step_ratio = 0.0;   ///< DTMIN as a fraction of the first step
  HourglassDefinition default_hourglass;  ///< *CONTROL_HOURGLASS or built-in defaults
  double history_interval = 0.0;          ///< 0 = default (see Solver)
  /// Time between field output frames (*DATABASE_BINARY_D3PLOT DT, or a study's); 0 = none.
  double field_output_interval = 0.0;
  /// Stop as unstable when kinetic + internal + hourglass exceeds this many times the energy
  /// put in (initial energy plus the magnitude of the external work). A measured balance error
  /// alone is no proof: a sudden start excites modes near the stability limit, whose full-step
  /// energy reads differ from the conserved one by a large factor, while a blow-up grows by
  /// orders of magnitude within a few cycles.
  double energy_growth_limit = 10.0;
  /// *CONTROL_TIMESTEP DT2MS: 0 none; negative: elements whose stable step is below |DT2MS| get
  /// mass so that they reach it (see core/src/solver/mass_scaling.hpp).
  double mass_scaling_time_step = 0.0;
  /// *CONTROL_CONTACT SLSFAC: the penalty scale of every contact interface; < 0 = not given
  /// (each kind's SLSFAC default, 0.1).
  double contact_penalty_scale = -1.0;
  /// *CONTROL_CONTACT IGNORE: 0 initial penetrations pushed out; 1, 2 taken as the reference.
  int contact_ignore_initial_penetration = 0;
};

struct HistoryRequests {
  std::vector<int64_t> node_ids;
  std::vector<int64_t> solid_ids;
  std::vector<SourceLocation> node_locations;   ///< where each node id was asked for
  std::vector<SourceLocation> solid_locations;  ///< where each solid id was asked for
};

/// *SET_SOLID, *SET_SHELL: element ids (of solids, of shells).
struct ElementSet {
  int64_t id = 0;
  std::string title;
  std::vector<int64_t> element_ids;
  SourceLocation location;
};
using SolidSet = ElementSet;

/// *DATABASE_CROSS_SECTION_PLANE or _SET: where a resultant force and moment are measured
/// (core/src/sensors/cross_sections.hpp defines which elements and nodes the cut takes).
struct CrossSectionDefinition {
  int64_t id = 0;
  std::string title;
  bool is_plane = true;
  // Plane: normal from the tail (XCT, YCT, ZCT) to the head (XCH, YCH, ZCH); RADIUS > 0 a
  // circle about the tail; else LENL x LENM (0 = unbounded) along the edge towards XHEV.
  int64_t part_set_id = 0;  ///< PSID, 0 = all parts
  std::array<double, 3> tail{}, head{}, edge_head{};
  double radius = 0.0, length_l = 0.0, length_m = 0.0;
  // Set: the section's nodes and the solid elements whose forces on them are summed.
  int64_t node_set_id = 0;   ///< NSID
  int64_t solid_set_id = 0;  ///< HSID
  SourceLocation location;
};

/// *SENSOR_DEFINE_NODE, *ELEMENT_SEATBELT_ACCELEROMETER or *SENSOR_DEFINE_ANGLE: what a node
/// sensor measures (core/src/sensors/node_sensors.hpp defines each kind).
struct NodeSensorDefinition {
  enum class Kind { coordinate, velocity, acceleration, accelerometer, angle };
  Kind kind = Kind::coordinate;
  int64_t id = 0;
  std::array<int64_t, 3> node_ids{};  ///< 0 = not given (NODE2 of *SENSOR_DEFINE_NODE)
  std::array<double, 3> axis{};       ///< the angle's axis NX NY NZ; zero = the angle in space
  bool remove_body_loads = false;     ///< an accelerometer's IGRAV 1
  SourceLocation location;
};

/// *SENSOR_DEFINE_ELEMENT(_SET): an element's (or a set's) stress, strain, elongation or
/// failure (core/src/sensors/element_sensors.hpp defines each).
struct ElementSensorDefinition {
  int64_t id = 0;
  std::string element_type = "SOLID";  ///< ETYPE: SOLID or DISC-ELE
  int64_t element_id = 0;              ///< ELEMID, or the *SET_SOLID id with _SET
  bool is_set = false;
  std::string component;            ///< COMP (XX ... ZX, PRIN1-3, HYDR, MAXS, VM); blank for DLEN, FAIL
  std::string quantity = "STRESS";  ///< CTYPE: STRESS, STRAIN, DLEN or FAIL
  std::string set_option = "AVG";   ///< SETOPT: AVG, MAX, MIN or SUM
  SourceLocation location;
};

/// *ELEMENT_MASS (one node) or *ELEMENT_MASS_NODE_SET (the mass split equally over the set).
struct PointMass {
  int64_t id = 0;
  int64_t node_id = 0;      ///< the node, or 0 when node_set_id is given
  int64_t node_set_id = 0;  ///< _NODE_SET
  double mass = 0.0;
  int64_t part_id = 0;  ///< PID, for the mass report only (0 = none)
  SourceLocation location;
};

/// *RIGIDWALL_PLANAR (_FINITE, _MOVING, _ID): a plane that the nodes of a set cannot cross
/// (core/src/contact/rigid_walls.hpp defines the wall's action and its friction).
struct RigidWallDefinition {
  int64_t id = 0;  ///< RWID of the _ID card, else the place among the deck's walls
  std::string title;
  int64_t node_set_id = 0;           ///< NSID, 0 = every node
  int64_t excluded_node_set_id = 0;  ///< NSIDEX, 0 = none
  double birth = 0.0;                ///< BIRTH: the wall acts from this time
  double death = 1e20;               ///< DEATH: and until this one
  /// The outward normal points from the tail (XT, YT, ZT) to the head (XH, YH, ZH): the nodes
  /// stay on the side it points to.
  std::array<double, 3> tail{}, head{};
  double friction = 0.0;  ///< FRIC: 0 frictionless, 0 < FRIC < 1 Coulomb, 1 no sliding
  /// _FINITE: the rectangle [0, LENL] x [0, LENM] from the tail along l, towards (XHEV, YHEV,
  /// ZHEV), and m = n x l.
  bool finite = false;
  std::array<double, 3> edge_head{};
  double length_l = 0.0, length_m = 0.0;
  /// _MOVING: the wall is a body of MASS moving along its normal, at V0 at the start.
  bool moving = false;
  double mass = 0.0, initial_velocity = 0.0;
  SourceLocation location;
};

/// A *CONTACT_... interface read for a loaded contact kind (plugins/contact/README.md): the
/// core's fields (sides, birth and death, bucket sort) and the kind's parameters.
struct ContactDefinition {
  int64_t id = 0;  ///< CID of the _ID card, else the place among the deck's interfaces
  std::string title;
  std::string keyword;  ///< with '*', without the _ID and _TITLE options
  const talus_contact_kind* kind = nullptr;
  /// SSID, MSID and their types SSTYP, MSTYP: 0 segment set, 1 shell element set, 2 part set,
  /// 3 part, 4 node set (slave side only), 5 every part (the id ignored).
  int64_t slave_id = 0, master_id = 0;
  int slave_type = 0, master_type = 0;
  double birth = 0.0, death = 1e20;  ///< BT, DT
  int64_t sort_interval = 0;         ///< BSORT: cycles between bucket sorts, 0 = chosen by the core
  std::vector<double> props;         ///< the kind's parameters, in its schema order
  SourceLocation location;
  /// _MPP card IGNORE: 0 initial penetrations pushed out, 1 or 2 taken as the reference; -1: not
  /// given (*CONTROL_CONTACT IGNORE applies).
  int ignore_initial_penetration = -1;
  /// Card 3 SST, MST: contact thickness of the slave, master side's shells (0: the shells' own),
  /// and SFST, SFMT: scale factors on the shells' own thickness (core/src/contact/shell_segments.hpp).
  double slave_shell_thickness = 0.0, master_shell_thickness = 0.0;
  double slave_thickness_scale = 1.0, master_thickness_scale = 1.0;
};

/// One parameter override by path, e.g. materials/1/E=0.2.
struct ParameterOverride {
  std::string path;
  double value = 0.0;
};

/// A keyword that no core reader or loaded plugin answers to, counted over the deck.
struct UnsupportedKeyword {
  std::string keyword;  ///< with '*', upper case, options included
  size_t count = 0;
  SourceLocation first;
  bool changes_physics = true;  ///< false for pure output requests
  /// For element keywords: records per part id, so `talus check` can count what it skips.
  std::map<int64_t, size_t> elements_per_part;
  /// For material and section keywords: the ids they define (first field), to name a part's
  /// dangling reference.
  std::vector<int64_t> ids;
};

/// A part left out of the model because its section or material was skipped as unsupported.
struct SkippedPart {
  PartDefinition part;
  std::string reason;
};

/// What reading the deck found beyond the model itself.
struct InputReport {
  std::vector<std::string> files;  ///< every file read, the main deck first
  size_t parameters = 0;           ///< *PARAMETER definitions visible globally
  std::vector<UnsupportedKeyword> unsupported;
  std::vector<SkippedPart> skipped_parts;
  std::vector<std::string> warnings;  ///< "file:line: text", each once

  /// Whether any unsupported keyword would change the physics.
  bool has_unsupported_physics() const;
};

struct Model {
  std::string title;
  std::string source_file;
  std::string unit_system = "mm ms kg kN (stress GPa)";
  NodeArrays nodes;
  std::map<int64_t, MaterialDefinition> materials;
  std::map<int64_t, SectionDefinition> sections;
  std::map<int64_t, HourglassDefinition> hourglass;
  std::map<int64_t, PartDefinition> parts;
  std::map<int64_t, NodeSet> node_sets;
  std::map<int64_t, PartSet> part_sets;
  std::map<int64_t, Curve> curves;
  std::vector<ElementDefinition> solids;
  std::vector<ElementDefinition> shells;     ///< *ELEMENT_SHELL
  std::vector<ElementDefinition> beams;      ///< *ELEMENT_BEAM
  std::vector<ElementDefinition> discretes;  ///< *ELEMENT_DISCRETE
  std::vector<NodalConstraint> constraints;
  std::vector<InitialSpin> initial_spins;  ///< *INITIAL_VELOCITY VXR VYR VZR
  std::vector<PrescribedMotion> prescribed_motions;
  std::vector<BodyLoad> body_loads;
  Controls controls;
  HistoryRequests histories;
  InputReport input;
  RigidBodyDefinitions rigid;  ///< *MAT_RIGID bodies, rigid-body constraints and joints
  std::map<int64_t, SolidSet> solid_sets;
  std::vector<CrossSectionDefinition> cross_sections;
  std::vector<PointMass> point_masses;
  std::map<int64_t, CoordinateSystemDefinition> coordinate_systems;  ///< *DEFINE_COORDINATE_NODES/_SYSTEM
  std::vector<NodeSensorDefinition> node_sensors;
  std::vector<ElementSensorDefinition> element_sensors;
  std::vector<RigidWallDefinition> rigid_walls;  ///< *RIGIDWALL_PLANAR, in deck order
  std::vector<ContactDefinition> contacts;       ///< *CONTACT_... interfaces, in deck order
  std::map<int64_t, SegmentSet> segment_sets;    ///< *SET_SEGMENT
  std::map<int64_t, ElementSet> shell_sets;      ///< *SET_SHELL (_LIST): shell element ids

  /// The elements of a family by its element keyword ("*ELEMENT_SHELL"); throws for an unknown one.
  const std::vector<ElementDefinition>& elements_of(const std::string& element_keyword) const;
  std::vector<ElementDefinition>& elements_of(const std::string& element_keyword);
  const Curve& curve(int64_t id, const SourceLocation& where) const;
  const NodeSet& node_set(int64_t id, const SourceLocation& where) const;
  const PartSet& part_set(int64_t id, const SourceLocation& where) const;
};

/// Applies overrides such as "materials/1/E" to the model, checking the path and bounds.
void apply_parameter_overrides(Model& model, const std::vector<ParameterOverride>& overrides);

/// Parses "materials/1/E=0.2" into an override; throws InputError on a malformed text.
ParameterOverride parse_parameter_override(const std::string& text);

/// Checks every material's parameters against its schema (required, bounds, integer).
void validate_material_parameters(const Model& model);

}  // namespace talus
