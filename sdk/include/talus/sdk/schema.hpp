// Builders for parameter and state-variable schemas, so that a kind's table reads like a list.
#pragma once

#include <talus/abi.h>

#include <cmath>

namespace talus::sdk {

inline constexpr double no_lower_bound = -HUGE_VAL;
inline constexpr double no_upper_bound = HUGE_VAL;

/// The inclusive range a parameter's value must lie in; an end left out is unbounded:
/// {0.0} is "at least 0", {-0.999, 0.4999} both ends, {} none. A type of its own, so that
/// switching between parameter() and required_parameter() cannot silently read a default as a
/// bound (or a bound as the flags): the call no longer compiles until it is written again.
struct Bounds {
  double lower = no_lower_bound;
  double upper = no_upper_bound;
};

/// A parameter with a default; `flags` from talus_parameter_flags.
constexpr talus_parameter parameter(const char* name, const char* doc, const char* dimension,
                                    double default_value, Bounds bounds = {}, uint32_t flags = 0) {
  return talus_parameter{sizeof(talus_parameter), name,         doc,          dimension,
                         default_value,           bounds.lower, bounds.upper, flags};
}

/// A parameter the deck must give: the same as parameter() without the default.
constexpr talus_parameter required_parameter(const char* name, const char* doc, const char* dimension,
                                             Bounds bounds = {}, uint32_t flags = 0) {
  return parameter(name, doc, dimension, 0.0, bounds, flags | TALUS_PARAMETER_REQUIRED);
}

constexpr talus_state_variable state_variable(const char* name, const char* doc, const char* dimension,
                                              double initial_value = 0.0, uint32_t flags = 0) {
  return talus_state_variable{sizeof(talus_state_variable), name, doc, dimension, initial_value, flags};
}

/// One field of a card: which card, its width, which parameter it fills (null: skipped).
constexpr talus_card_field field(uint32_t card, uint32_t width, const char* parameter_name) {
  return talus_card_field{card, width, parameter_name};
}

template <class FieldArray>
constexpr talus_keyword_binding keyword(const char* name, const FieldArray& fields) {
  return talus_keyword_binding{sizeof(talus_keyword_binding), name, fields.data(),
                               static_cast<uint32_t>(fields.size())};
}

}  // namespace talus::sdk
