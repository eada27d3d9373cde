// A load curve read from a two-column CSV file (x,y per line), for `talus material-test --curve`:
// the curves a material kind reads through the host services (a foam's loading curve, a rubber's
// test curve, a hardening curve) without a deck.
#pragma once

#include <talus/curve.hpp>

#include <cstdint>
#include <filesystem>

namespace talus {

/// Curve `id` from `file`: lines "x,y" with strictly increasing x; blank lines and lines starting
/// with '#' are skipped, and so is a first line that is not two numbers (a header such as "x,y").
/// Throws InputError naming the file and line of a malformed row.
Curve read_curve_table(const std::filesystem::path& file, int64_t id);

}  // namespace talus
