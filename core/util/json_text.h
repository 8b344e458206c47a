#pragma once
// Text for the JSON files GazeLab writes (session.json, the evaluations' reports).
#include <string>

namespace gazelab {

// `s` as the inside of a JSON string: quotes, backslashes and control characters escaped.
std::string jsonEscape(const std::string& s);
// `s` as a JSON string, quotes included.
inline std::string jsonQuoted(const std::string& s) { return "\"" + jsonEscape(s) + "\""; }

}  // namespace gazelab
