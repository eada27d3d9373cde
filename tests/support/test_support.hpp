// Helpers the tests share: write keyword decks of generated meshes, temporary folders, CSV.
// Meshes are generated here, never committed.
#pragma once

#include <talus/deck_builder.hpp>
#include <talus/plugin_host.hpp>
#include <talus/solver.hpp>

// GoogleTest names the decks keep_test_deck() keeps; a program built without it (a benchmark
// that borrows the mesh helpers) does without.
#if __has_include(<gtest/gtest.h>)
#include <gtest/gtest.h>
#define TALUS_TEST_SUPPORT_NAMES_TESTS 1
#endif
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::testing {

/// A fresh folder under the system temporary folder, removed when the object goes.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("talus_test_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static int& counter() {
    static int value = 0;
    return value;
  }
  std::filesystem::path path_;
};

/// A structured box of nx x ny x nz hexahedra spanning [0, size] with optional distortion.
struct BoxMesh {
  int nx = 1, ny = 1, nz = 1;
  std::array<double, 3> size{1.0, 1.0, 1.0};
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  int64_t first_node = 1;
  int64_t first_element = 1;
  int64_t part = 1;
  /// Moves a node; receives grid indices and the regular position.
  std::function<void(int, int, int, std::array<double, 3>&)> distort;

  int64_t node_id(int i, int j, int k) const { return first_node + i + (nx + 1) * (j + (ny + 1) * k); }
  int64_t n_nodes() const { return static_cast<int64_t>(nx + 1) * (ny + 1) * (nz + 1); }
  std::array<double, 3> position(int i, int j, int k) const {
    std::array<double, 3> x{origin[0] + size[0] * i / nx, origin[1] + size[1] * j / ny,
                            origin[2] + size[2] * k / nz};
    if (distort) distort(i, j, k, x);
    return x;
  }
  /// Node ids where a predicate on grid indices holds.
  std::vector<int64_t> nodes_where(const std::function<bool(int, int, int)>& predicate) const {
    std::vector<int64_t> ids;
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
          if (predicate(i, j, k)) ids.push_back(node_id(i, j, k));
    return ids;
  }
  /// *NODE and *ELEMENT_SOLID cards in the small fixed format.
  std::string cards() const {
    std::ostringstream text;
    char line[160];
    text << "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
          const auto x = position(i, j, k);
          std::snprintf(line, sizeof(line), "%8lld%16.9g%16.9g%16.9g\n",
                        static_cast<long long>(node_id(i, j, k)), x[0], x[1], x[2]);
          text << line;
        }
    text << "*ELEMENT_SOLID\n";
    int64_t element = first_element;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int64_t n[8] = {node_id(i, j, k),
                                node_id(i + 1, j, k),
                                node_id(i + 1, j + 1, k),
                                node_id(i, j + 1, k),
                                node_id(i, j, k + 1),
                                node_id(i + 1, j, k + 1),
                                node_id(i + 1, j + 1, k + 1),
                                node_id(i, j + 1, k + 1)};
          std::snprintf(line, sizeof(line), "%8lld%8lld", static_cast<long long>(element++),
                        static_cast<long long>(part));
          text << line;
          for (int64_t id : n) {
            std::snprintf(line, sizeof(line), "%8lld", static_cast<long long>(id));
            text << line;
          }
          text << '\n';
        }
    return text.str();
  }
};

/// Fixed-format card line of 10-wide fields.
inline std::string card(const std::vector<std::string>& fields) {
  std::string line;
  char item[64];
  for (const auto& field : fields) {
    std::snprintf(item, sizeof(item), "%10s", field.c_str());
    line += item;
  }
  return line + "\n";
}

/// A number that fits a 10-column field: six significant digits where they fit, fewer where
/// they do not (0.000123457 would run into the next field, which a fixed-format reader then
/// reads as its own value).
inline std::string number(double value) {
  char text[32];
  for (const char* format : {"%.6g", "%.5g", "%.4g", "%.3e", "%.2e"}) {
    std::snprintf(text, sizeof(text), format, value);
    if (std::strlen(text) <= 10) break;
  }
  return text;
}

inline std::string integer(int64_t value) {
  return std::to_string(value);
}

/// *SET_NODE_LIST with the given id.
inline std::string node_set_cards(int64_t id, const std::vector<int64_t>& nodes) {
  std::string text = "*SET_NODE_LIST\n" + card({integer(id)});
  for (size_t k = 0; k < nodes.size(); k += 8) {
    std::vector<std::string> fields;
    for (size_t m = k; m < std::min(nodes.size(), k + 8); ++m) fields.push_back(integer(nodes[m]));
    text += card(fields);
  }
  return text;
}

/// *DEFINE_CURVE with 2 x E20 point lines.
inline std::string curve_cards(int64_t id, const std::vector<std::pair<double, double>>& points) {
  std::string text = "*DEFINE_CURVE\n" + card({integer(id)});
  char line[64];
  for (const auto& [x, y] : points) {
    std::snprintf(line, sizeof(line), "%20.12e%20.12e\n", x, y);
    text += line;
  }
  return text;
}

/// Part 1 with section 1 (ELFORM 1) and an elastic material 1.
inline std::string elastic_part_cards(double density, double youngs_modulus, double poisson_ratio,
                                      int64_t hourglass_id = 0) {
  return "*PART\nsolid part\n" + card({"1", "1", "1", "0", integer(hourglass_id)}) + "*SECTION_SOLID\n" +
         card({"1", "1"}) + "*MAT_ELASTIC\n" +
         card({"1", number(density), number(youngs_modulus), number(poisson_ratio)});
}

/// A 2 x 2 x 10 column fixed at its base and moving down at 1 mm/ms with TSSFAC = 1.5: the step
/// exceeds the central difference stability limit 2/omega_max by half again, so the highest mode
/// grows by a large factor every cycle and the run must stop. `extra` adds cards (outputs).
inline std::string unstable_column_deck(const std::string& extra) {
  BoxMesh mesh;
  mesh.nx = 2;
  mesh.ny = 2;
  mesh.nz = 10;
  mesh.size = {2.0, 2.0, 10.0};
  const auto base = mesh.nodes_where([](int, int, int k) { return k == 0; });
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"1.0"}) + "*CONTROL_TIMESTEP\n" + card({"0.0", "1.5"}) +
         mesh.cards() + elastic_part_cards(1e-6, 0.2, 0.3) + node_set_cards(1, base) + "*BOUNDARY_SPC_SET\n" +
         card({"1", "0", "1", "1", "1"}) + "*INITIAL_VELOCITY\n" + card({"0"}) + card({"0", "0", "-1"}) +
         extra + "*END\n";
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream stream(path);
  stream << text;
  if (!stream) throw std::runtime_error("cannot write " + path.string());
}

/// The lines of a text file.
inline std::vector<std::string> read_text_lines(const std::filesystem::path& path) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot read " + path.string());
  std::vector<std::string> lines;
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

/// A CSV history: the units line, the header, then numbers by column name.
struct CsvTable {
  std::string units_line;
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> values;
  const std::vector<double>& operator[](const std::string& name) const { return values.at(name); }
  size_t rows() const { return values.empty() ? 0 : values.begin()->second.size(); }
};

inline CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot read " + path.string());
  CsvTable table;
  std::getline(stream, table.units_line);
  std::string header;
  // Further comment lines after the units line (e.g. how the file was made) are skipped.
  while (std::getline(stream, header) && !header.empty() && header[0] == '#') {
  }
  std::stringstream names(header);
  for (std::string name; std::getline(names, name, ',');) table.columns.push_back(name);
  for (std::string row; std::getline(stream, row);) {
    std::stringstream items(row);
    size_t column = 0;
    for (std::string item; std::getline(items, item, ','); ++column)
      table.values[table.columns.at(column)].push_back(std::stod(item));
  }
  return table;
}

/// A registry with the built-in plugins.
inline std::unique_ptr<PluginRegistry> builtin_registry() {
  auto registry = std::make_unique<PluginRegistry>();
  for (const auto& result : registry->load_directory(PluginRegistry::builtin_plugin_directory()))
    if (result.status != LoadStatus::ok) throw std::runtime_error(result.message);
  return registry;
}

/// A model ready to run, with the registry and model it refers to kept alive.
struct PreparedRun {
  std::unique_ptr<PluginRegistry> registry;
  std::unique_ptr<Model> model;
  std::unique_ptr<Solver> solver;
};

/// The folder named by $TALUS_TEST_DECK_FOLDER gets a copy of every deck a test prepares, as
/// <suite>.<test>.<n>.k, so that the decks the tests generate can be run with `talus run`
/// (scripts/history-hashes records their histories' hashes to compare two builds).
inline void keep_test_deck(const std::string& deck_text) {
  const char* folder = std::getenv("TALUS_TEST_DECK_FOLDER");
  if (folder == nullptr || *folder == '\0') return;
  std::string name = "outside_a_test";
#ifdef TALUS_TEST_SUPPORT_NAMES_TESTS
  if (const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info())
    name = std::string(test->test_suite_name()) + "." + test->name();
#endif
  static std::map<std::string, int> decks_of_test;
  std::string file_name = name + "." + std::to_string(decks_of_test[name]++) + ".k";
  for (char& c : file_name)
    if (c == '/') c = '_';  // parameterised test names
  std::filesystem::create_directories(folder);
  std::ofstream(std::filesystem::path(folder) / file_name) << deck_text;
}

/// Parses deck text (file name "test.k"), builds the model with the built-in plugins and a
/// solver with `options`.
inline PreparedRun prepare_run(const std::string& deck_text, RunOptions options = {}) {
  keep_test_deck(deck_text);
  PreparedRun run;
  run.registry = builtin_registry();
  run.model =
      std::make_unique<Model>(build_model(parse_deck_text(deck_text, "test.k"), *run.registry, "test.k"));
  run.solver = std::make_unique<Solver>(*run.model, *run.registry, std::move(options));
  return run;
}

/// Von Mises equivalent of a Voigt stress.
inline double von_mises(const std::array<double, 6>& s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

}  // namespace talus::testing
