// The JSON object of an injury evaluation's results, for `talus injury evaluate` and a run's
// injury.json (core/src/injury/run_injury.cpp): both print this same object.
#pragma once

#include <talus/injury.hpp>

#include <nlohmann/json.hpp>

namespace talus {

/// {"HIC15": {"value": ..., "unit": ..., "t1": ..., "t2": ..., "time_unit": ..., "risk": {...},
/// "note": ...}, ...} in the kind's result order.
nlohmann::ordered_json injury_results_object(const InjuryReport& report);

}  // namespace talus
