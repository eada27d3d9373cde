#include <talus/channel_table.hpp>
#include <talus/error.hpp>
#include <talus/nearest_name.hpp>
#include <talus/units.hpp>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace talus {
namespace {

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream stream(text);
  while (std::getline(stream, part, separator)) parts.push_back(trimmed(part));
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

}  // namespace

int ChannelTable::column_index(const std::string& name) const {
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

ChannelTable parse_channel_table(const std::string& text, const std::string& file_name) {
  ChannelTable table;
  table.file = file_name;
  std::istringstream stream(text);
  std::string line;
  int line_number = 0;
  auto error = [&](int at, const std::string& message) { return InputError({file_name, at, 0}, message); };

  // The units line.
  if (!std::getline(stream, line)) throw error(1, "empty channel table: expected '# units: t=ms, ...'");
  ++line_number;
  const std::string first = trimmed(line);
  const std::string prefix = "# units:";
  if (first.compare(0, prefix.size(), prefix) != 0)
    throw error(
        1, "a channel table starts with a units line '# units: t=ms, name=unit, ...', not '" + first + "'");
  std::map<std::string, std::string> unit_of;
  for (const std::string& pair : split(first.substr(prefix.size()), ',')) {
    const size_t equals = pair.find('=');
    if (equals == std::string::npos || equals == 0)
      throw error(1, "units line: expected name=unit, got '" + pair + "'");
    const std::string name = trimmed(pair.substr(0, equals)), unit = trimmed(pair.substr(equals + 1));
    if (!parse_unit(unit))
      throw error(1, "units line: column '" + name + "' has unit '" + unit +
                         "', which Talus does not know (e.g. ms, s, g, m/s^2, mm/ms^2, kN, N*m, deg, mm, -)");
    unit_of[name] = unit;
  }
  table.units_line = 1;

  // Further comments, then the header.
  while (std::getline(stream, line)) {
    ++line_number;
    const std::string content = trimmed(line);
    if (content.empty() || content[0] == '#') continue;
    table.header_line = line_number;
    table.names = split(content, ',');
    break;
  }
  if (table.names.empty())
    throw error(line_number, "the channel table has no header row after its units line");
  for (const std::string& name : table.names) {
    if (name.empty()) throw error(table.header_line, "header: an empty column name");
    const auto found = unit_of.find(name);
    if (found == unit_of.end())
      throw error(1, "units line: no unit for column '" + name + "' of the header (line " +
                         std::to_string(table.header_line) + ")");
    table.units.push_back(found->second);
  }
  table.columns.assign(table.names.size(), {});

  // Rows.
  while (std::getline(stream, line)) {
    ++line_number;
    const std::string content = trimmed(line);
    if (content.empty() || content[0] == '#') continue;
    const std::vector<std::string> fields = split(content, ',');
    if (fields.size() != table.names.size())
      throw error(line_number, std::to_string(fields.size()) + " fields where the header has " +
                                   std::to_string(table.names.size()));
    for (size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(fields[c].c_str(), &end);
      if (fields[c].empty() || *end != '\0' || errno == ERANGE)
        throw InputError({file_name, line_number, 0},
                         "column '" + table.names[c] + "': '" + fields[c] + "' is not a number");
      table.columns[c].push_back(value);
    }
    table.row_lines.push_back(line_number);
  }
  if (table.rows() == 0) throw error(line_number, "the channel table has no rows");
  return table;
}

ChannelTable read_channel_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError({file.string(), 0, 0}, "cannot open the channel table");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_channel_table(text.str(), file.string());
}

}  // namespace talus
