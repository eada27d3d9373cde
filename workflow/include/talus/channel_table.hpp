// Channel tables: the CSV files of sampled channels that runs write in histories/ and that
// `talus injury evaluate` reads. Layout:
//   # units: t=ms, ax=g, ay=g, az=g        (name=unit for every column; the first line)
//   # any further comment lines
//   t,ax,ay,az                            (the header row)
//   0,0.1,0,0                             (numbers, one row per sample)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace talus {

struct ChannelTable {
  std::string file;                          ///< as named in messages
  std::vector<std::string> names;            ///< column names, header order
  std::vector<std::string> units;            ///< the unit of each column, from the units line
  std::vector<std::vector<double>> columns;  ///< columns[c][row]
  std::vector<int> row_lines;                ///< the file line of each row (1-based)
  int units_line = 1;
  int header_line = 2;

  /// Index of a column, or -1.
  int column_index(const std::string& name) const;
  size_t rows() const { return row_lines.size(); }
};

/// Parses a channel table's text; every problem is an InputError naming file:line (and the
/// column when one is at fault): no units line, a column without a unit or a unit the core does
/// not know, a row with the wrong number of fields or a field that is not a number.
ChannelTable parse_channel_table(const std::string& text, const std::string& file_name);
ChannelTable read_channel_table(const std::filesystem::path& file);

}  // namespace talus
