#include "config/key_value_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "util/text_file.h"

namespace gazelab {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool isIdentifier(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

std::string joinIssues(const std::vector<FileIssue>& issues) {
  std::string out;
  for (const auto& i : issues) {
    if (!out.empty()) out += "\n";
    out += i.toString();
  }
  return out;
}

}  // namespace

std::string FileIssue::toString() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!field.empty()) s += field + ": ";
  return s + message;
}

FileError::FileError(std::vector<FileIssue> issues) : std::runtime_error(joinIssues(issues)), issues_(std::move(issues)) {}

KeyValueDocument KeyValueDocument::load(const std::string& path) {
  return parse(readTextFile(path, 4 << 20, "a lab or protocol file"), path);
}

KeyValueDocument KeyValueDocument::parse(const std::string& text, const std::string& file_name) {
  KeyValueDocument doc;
  doc.file_name_ = file_name;
  std::vector<FileIssue> issues;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    if (raw.size() > 65536) {
      issues.push_back({file_name, line_no, "", "line of " + std::to_string(raw.size()) + " characters; at most 65536"});
      continue;
    }
    if (raw.find('\0') != std::string::npos) {
      issues.push_back({file_name, line_no, "", "holds a NUL byte: not a text file"});
      break;
    }
    std::string line = raw;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']') {
        issues.push_back({file_name, line_no, "", "section header lacks its closing ']'"});
        continue;
      }
      std::istringstream words(line.substr(1, line.size() - 2));
      Section s;
      s.line = line_no;
      words >> s.type >> s.name;
      std::string extra;
      words >> extra;
      if (!isIdentifier(s.type) || (!s.name.empty() && !isIdentifier(s.name)) || !extra.empty()) {
        issues.push_back({file_name, line_no, "", "bad section header '" + line + "' (expected [type] or [type name])"});
        continue;
      }
      doc.sections_.push_back(std::move(s));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      issues.push_back({file_name, line_no, "", "expected 'key = value', got '" + line + "'"});
      continue;
    }
    if (doc.sections_.empty()) {
      issues.push_back({file_name, line_no, "", "key outside of any [section]"});
      continue;
    }
    KeyValue kv{trim(line.substr(0, eq)), trim(line.substr(eq + 1)), line_no};
    Section& s = doc.sections_.back();
    if (!isIdentifier(kv.key)) {
      issues.push_back({file_name, line_no, "", "bad key '" + kv.key + "'"});
      continue;
    }
    const bool dup = std::any_of(s.entries.begin(), s.entries.end(), [&](const KeyValue& e) { return e.key == kv.key; });
    if (dup) {
      issues.push_back({file_name, line_no, "[" + s.label() + "] " + kv.key, "given twice in one section"});
      continue;
    }
    s.entries.push_back(std::move(kv));
  }
  if (!issues.empty()) throw FileError(std::move(issues));
  return doc;
}

std::vector<const Section*> KeyValueDocument::sectionsOfType(const std::string& type) const {
  std::vector<const Section*> out;
  for (const auto& s : sections_)
    if (s.type == type) out.push_back(&s);
  return out;
}

SectionReader::SectionReader(const KeyValueDocument& doc, const Section& section, std::vector<FileIssue>& issues)
    : doc_(doc), section_(section), issues_(issues), used_(section.entries.size(), false) {}

std::string SectionReader::fieldName(const std::string& key) const { return "[" + section_.label() + "] " + key; }

const KeyValue* SectionReader::find(const std::string& key) {
  for (size_t i = 0; i < section_.entries.size(); ++i) {
    if (section_.entries[i].key == key) {
      used_[i] = true;
      return &section_.entries[i];
    }
  }
  return nullptr;
}

bool SectionReader::has(const std::string& key) const {
  return std::any_of(section_.entries.begin(), section_.entries.end(), [&](const KeyValue& e) { return e.key == key; });
}

int SectionReader::line(const std::string& key) const {
  int at = section_.line;
  for (const auto& e : section_.entries)
    if (e.key == key) at = e.line;
  return at;
}

void SectionReader::fail(const std::string& key, const std::string& message) { issues_.push_back({doc_.fileName(), line(key), fieldName(key), message}); }

bool SectionReader::parseNumbers(const KeyValue& kv, int count, Eigen::VectorXd& out) {
  std::istringstream in(kv.value);
  std::vector<double> values;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    errno = 0;
    // Decimal only: strtod would also take hex ("0x1p3"), "inf" and "nan".
    const bool decimal = tok.find_first_not_of("0123456789+-.eE") == std::string::npos;
    const double v = decimal ? std::strtod(tok.c_str(), &end) : 0.0;
    if (!decimal || end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      issues_.push_back({doc_.fileName(), kv.line, fieldName(kv.key), "'" + tok + "' is not a number"});
      return false;
    }
    values.push_back(v);
  }
  if (static_cast<int>(values.size()) != count) {
    issues_.push_back({doc_.fileName(), kv.line, fieldName(kv.key),
                       "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                           std::to_string(values.size())});
    return false;
  }
  out = Eigen::Map<Eigen::VectorXd>(values.data(), count);
  return true;
}

Eigen::VectorXd SectionReader::numbers(const std::string& key, int count, std::optional<Eigen::VectorXd> fallback) {
  const KeyValue* kv = find(key);
  Eigen::VectorXd out = fallback.value_or(Eigen::VectorXd::Zero(count));
  if (!kv) {
    if (!fallback) issues_.push_back({doc_.fileName(), section_.line, fieldName(key), "missing required field"});
    return out;
  }
  Eigen::VectorXd parsed;
  if (parseNumbers(*kv, count, parsed)) out = parsed;
  return out;
}

double SectionReader::number(const std::string& key, std::optional<double> fallback, double min, double max) {
  std::optional<Eigen::VectorXd> fb;
  if (fallback) fb = Eigen::VectorXd::Constant(1, *fallback);
  const size_t before = issues_.size();
  const double v = numbers(key, 1, fb)(0);
  if (issues_.size() == before && (v < min || v > max)) {
    std::ostringstream msg;
    msg << "value " << v << " is outside [" << min << ", " << max << "]";
    fail(key, msg.str());
  }
  return v;
}

int SectionReader::integer(const std::string& key, std::optional<int> fallback, int min, int max) {
  const size_t before = issues_.size();
  const double v = number(key, fallback ? std::optional<double>(*fallback) : std::nullopt, min, max);
  if (issues_.size() == before && v != std::floor(v)) fail(key, "expected a whole number");
  return static_cast<int>(v);
}

Eigen::Vector2d SectionReader::vec2(const std::string& key, std::optional<Eigen::Vector2d> fallback) {
  std::optional<Eigen::VectorXd> fb;
  if (fallback) fb = Eigen::VectorXd(*fallback);
  return numbers(key, 2, fb);
}

Eigen::Vector3d SectionReader::vec3(const std::string& key, std::optional<Eigen::Vector3d> fallback) {
  std::optional<Eigen::VectorXd> fb;
  if (fallback) fb = Eigen::VectorXd(*fallback);
  return numbers(key, 3, fb);
}

Eigen::Vector2d SectionReader::range(const std::string& key, std::optional<Eigen::Vector2d> fallback, double min,
                                     double max) {
  const size_t before = issues_.size();
  const Eigen::Vector2d r = vec2(key, fallback);
  if (issues_.size() == before) {
    if (r.x() > r.y()) fail(key, "range's low end is above its high end");
    else if (r.x() < min || r.y() > max) {
      std::ostringstream msg;
      msg << "range must lie within [" << min << ", " << max << "]";
      fail(key, msg.str());
    }
  }
  return r;
}

std::string SectionReader::word(const std::string& key, const std::vector<std::string>& choices,
                                std::optional<std::string> fallback) {
  const KeyValue* kv = find(key);
  if (!kv) {
    if (!fallback) issues_.push_back({doc_.fileName(), section_.line, fieldName(key), "missing required field"});
    return fallback.value_or(choices.empty() ? "" : choices.front());
  }
  if (std::find(choices.begin(), choices.end(), kv->value) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    issues_.push_back({doc_.fileName(), kv->line, fieldName(key), "'" + kv->value + "' is not one of: " + list});
    return fallback.value_or(choices.front());
  }
  return kv->value;
}

std::string SectionReader::text(const std::string& key, std::optional<std::string> fallback, size_t max_length) {
  const KeyValue* kv = find(key);
  if (!kv) {
    if (!fallback) issues_.push_back({doc_.fileName(), section_.line, fieldName(key), "missing required field"});
    return fallback.value_or("");
  }
  if (kv->value.size() > max_length) {
    issues_.push_back({doc_.fileName(), kv->line, fieldName(key),
                       "text of " + std::to_string(kv->value.size()) + " characters; at most " + std::to_string(max_length)});
    return kv->value.substr(0, max_length);
  }
  return kv->value;
}

Eigen::Vector3d SectionReader::position(const std::string& key, std::optional<Eigen::Vector3d> fallback) {
  const size_t before = issues_.size();
  const Eigen::Vector3d p = vec3(key, fallback);
  if (issues_.size() == before && p.cwiseAbs().maxCoeff() > 20.0) fail(key, "lies more than 20 m from the robot's base: not a place in a lab");
  return p;
}

Eigen::Vector2i SectionReader::imageSize(const std::string& key, std::optional<Eigen::Vector2i> fallback, int min, int max) {
  std::optional<Eigen::Vector2d> fb;
  if (fallback) fb = fallback->cast<double>();
  const size_t before = issues_.size();
  const Eigen::Vector2d v = vec2(key, fb);
  if (issues_.size() != before) return fallback.value_or(Eigen::Vector2i(min, min));
  if (v.x() != std::floor(v.x()) || v.y() != std::floor(v.y()) || v.minCoeff() < min || v.maxCoeff() > max) {
    fail(key, "an image size is two whole numbers of pixels within " + std::to_string(min) + ".." + std::to_string(max));
    return fallback.value_or(Eigen::Vector2i(min, min));
  }
  return v.cast<int>();
}

void SectionReader::finish() {
  for (size_t i = 0; i < section_.entries.size(); ++i)
    if (!used_[i])
      issues_.push_back({doc_.fileName(), section_.entries[i].line, fieldName(section_.entries[i].key), "unknown key"});
}

}  // namespace gazelab
