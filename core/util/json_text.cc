#include "util/json_text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace gazelab {

std::string jsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string jsonWithoutNonFinite(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  bool in_string = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < json.size()) out += json[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    // A bare word: a number, true, false, null, or what printf made of a non-finite double.
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '-') {
      size_t j = i + 1;
      while (j < json.size() && ((json[j] >= 'a' && json[j] <= 'z') || (json[j] >= 'A' && json[j] <= 'Z'))) ++j;
      std::string word = json.substr(i, j - i);
      for (auto& ch : word) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
      if (word == "nan" || word == "-nan" || word == "inf" || word == "-inf" || word == "infinity" || word == "-infinity") {
        out += "null";
        i = j - 1;
        continue;
      }
    }
    out += c;
  }
  return out;
}

namespace {

// A recursive-descent check of RFC 8259's grammar; `error` is set at the first fault.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& t) : t_(t) {}

  std::optional<std::string> check() {
    space();
    value(0);
    space();
    if (!error_ && i_ < t_.size()) fail("text after the JSON value");
    return error_;
  }

 private:
  void fail(const std::string& what) {
    if (error_) return;
    const long line = 1 + std::count(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(std::min(i_, t_.size())), '\n');
    error_ = "line " + std::to_string(line) + ": " + what;
  }
  bool more() const { return !error_ && i_ < t_.size(); }
  void space() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) ++i_;
  }
  bool eat(char c) {
    space();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void word(const char* w) {
    for (const char* p = w; *p; ++p, ++i_)
      if (i_ >= t_.size() || t_[i_] != *p) return fail(std::string("expected ") + w);
  }
  void string() {
    ++i_;  // the opening quote
    while (true) {
      if (i_ >= t_.size()) return fail("a string is not closed");
      const unsigned char c = static_cast<unsigned char>(t_[i_++]);
      if (c == '"') return;
      if (c < 0x20) return fail("a control character inside a string");
      if (c == '\\') {
        if (i_ >= t_.size()) return fail("a string is not closed");
        const char e = t_[i_++];
        if (e == 'u') {
          for (int k = 0; k < 4; ++k, ++i_)
            if (i_ >= t_.size() || !std::isxdigit(static_cast<unsigned char>(t_[i_]))) return fail("a bad \\u escape");
        } else if (std::string("\"\\/bfnrt").find(e) == std::string::npos) {
          return fail("a bad escape in a string");
        }
      }
    }
  }
  void number() {
    const size_t start = i_;
    if (t_[i_] == '-') ++i_;
    auto digits = [&] {
      const size_t from = i_;
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
      return i_ > from;
    };
    if (i_ < t_.size() && t_[i_] == '0') ++i_;
    else if (!digits()) return fail("a bad number");
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      if (!digits()) return fail("a bad number");
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (!digits()) return fail("a bad number");
    }
    if (i_ == start) fail("a bad number");
  }
  void value(int depth) {
    if (depth > 64) return fail("nested deeper than 64");
    space();
    if (i_ >= t_.size()) return fail("the text ends where a value should be");
    const char c = t_[i_];
    if (c == '{') {
      ++i_;
      if (eat('}')) return;
      do {
        space();
        if (i_ >= t_.size() || t_[i_] != '"') return fail("expected a member's name in quotes");
        string();
        if (!eat(':')) return fail("expected ':' after a member's name");
        value(depth + 1);
      } while (more() && eat(','));
      if (!error_ && !eat('}')) fail("expected ',' or '}' in an object");
    } else if (c == '[') {
      ++i_;
      if (eat(']')) return;
      do value(depth + 1);
      while (more() && eat(','));
      if (!error_ && !eat(']')) fail("expected ',' or ']' in an array");
    } else if (c == '"') {
      string();
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      number();
    } else if (c == 't') {
      word("true");
    } else if (c == 'f') {
      word("false");
    } else if (c == 'n') {
      word("null");
    } else {
      fail("not a JSON value");
    }
  }

  const std::string& t_;
  size_t i_ = 0;
  std::optional<std::string> error_;
};

}  // namespace

std::optional<std::string> jsonSyntaxError(const std::string& text) { return JsonChecker(text).check(); }

}  // namespace gazelab
