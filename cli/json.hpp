// The one JSON layer of the commands: every command builds its output as a Json value
// (keys in the order set, which is the order docs/json.md lists) and writes it with
// json_text, in the form docs/json.md gives.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace brepscope::cli {

/// A command's JSON output as it is built: objects keep their keys in insertion order.
using Json = nlohmann::ordered_json;

/// How angles in degrees are written (docs/json.md): 0 in the shortest form like every
/// number, else to this many significant digits, for the members whose key ends in `_deg`
/// (and the numbers of their arrays).
struct JsonStyle {
    int degree_digits = 0;
};

/// Angles are known to the angular tolerance at best: `symmetry` writes them to twelve
/// significant digits (30 degrees as 30, not 29.999999999999996), `sector` to ten.
inline constexpr JsonStyle kSymmetryJson{12};
inline constexpr JsonStyle kSectorJson{10};

/// `v` on one line, ", " between members and elements and ": " after keys, numbers as
/// json_number writes them and strings as json_string does.
std::string json_text(const Json& v, const JsonStyle& style = {});

/// A number as JSON (and the text output) writes it: the shortest form that reads back to
/// the same double, "null" when it is not finite (a number the data cannot support is
/// never printed as sound); `significant_digits` > 0: rounded to that many, as printf's %g.
std::string json_number(double v, int significant_digits = 0);

/// `s` as a JSON string: quotes, backslashes and control characters escaped, every other
/// byte as it is (a name the file writes in another encoding stays what the file says).
std::string json_string(std::string_view s);

}  // namespace brepscope::cli
