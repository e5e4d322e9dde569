#pragma once
// JSON reading shared by the learner's JSON file forms (demo sets, policies, mission replays): a
// syntax error becomes an InputError naming the file and the byte, an integer field one naming
// the file and the field.

#include "usv/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

namespace usv::rl {

inline nlohmann::json parse_json_file_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(source + ": malformed JSON at byte " + std::to_string(error.byte) + ": " +
                     error.what());
  } catch (const nlohmann::json::out_of_range& error) {
    // a number too large for a double (1E2605): the parser throws this, not a parse_error
    throw InputError(source + ": malformed JSON: " + error.what());
  }
}

/// A JSON value as a message shows it: a number as written, anything else by its kind.
inline std::string json_shown(const nlohmann::json& value) {
  return value.is_number() ? value.dump() : std::string(value.type_name());
}

/// The integer `value` holds, as a T within [low, high] (by default T's whole range). Anything
/// else, a number with a fraction or an exponent (2.5, 1e300, 2.0), a non-finite one, one out of
/// range, or another type, throws InputError "SOURCE: FIELD: expected an integer in [LOW, HIGH],
/// got VALUE". nlohmann's own get<T> truncates 2.5, wraps -1 into an unsigned T and converts a
/// double beyond T's range (1e300, or an integer too long for 64 bits, which parses as a double)
/// with undefined behaviour, so no integer field of a file is read through it.
template <class T>
T json_integer(const nlohmann::json& value, const std::string& source, const std::string& field,
               T low = std::numeric_limits<T>::min(), T high = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "an integer type");
  // the parser keeps integers >= 0 unsigned and negative ones signed; a double is never taken
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (std::cmp_greater_equal(v, low) && std::cmp_less_equal(v, high)) return static_cast<T>(v);
  } else if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (std::cmp_greater_equal(v, low) && std::cmp_less_equal(v, high)) return static_cast<T>(v);
  }
  throw InputError(source + ": " + field + ": expected an integer in [" + std::to_string(low) +
                   ", " + std::to_string(high) + "], got " + json_shown(value));
}

}  // namespace usv::rl
