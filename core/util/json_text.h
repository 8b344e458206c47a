#pragma once
// Text for the JSON files GazeLab writes (session.json, the evaluations' reports).
#include <optional>
#include <string>

namespace gazelab {

// `s` as the inside of a JSON string: quotes, backslashes and control characters escaped.
std::string jsonEscape(const std::string& s);
// `s` as a JSON string, quotes included.
inline std::string jsonQuoted(const std::string& s) { return "\"" + jsonEscape(s) + "\""; }
// A JSON text with every bare number that printf made of a NaN or an infinity ("nan", "-nan",
// "inf", "-inf") outside the strings replaced by null: JSON has no such numbers.
std::string jsonWithoutNonFinite(const std::string& json);
// Nothing when `text` is one whole JSON value (RFC 8259) and nothing after it; otherwise where
// and what is wrong ("line 3: a string is not closed"). Nesting deeper than 64 is refused.
std::optional<std::string> jsonSyntaxError(const std::string& text);

}  // namespace gazelab
