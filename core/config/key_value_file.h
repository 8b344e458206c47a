#pragma once
// A small INI-style text format that remembers where every value came from, so that a bad
// lab or protocol file is refused with its file, line and field named.
//
//   # comment
//   [section]            or   [section name]
//   key = value          values are read as numbers, vectors, words or text by the reader
//
// Numbers are decimal (no hex, inf or nan); a file is at most 4 MB and a line 64 KB.
//
// SectionReader reads typed values; whatever key a reader never asked for is an unknown key.
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gazelab {

struct FileIssue {
  std::string file;
  int line = 0;         // 1-based; 0 when the file itself is the problem
  std::string field;    // "section.key" or "[section]"
  std::string message;
  std::string toString() const;
};

// Thrown with every issue found, so one run shows the operator all that is wrong.
class FileError : public std::runtime_error {
 public:
  explicit FileError(std::vector<FileIssue> issues);
  const std::vector<FileIssue>& issues() const { return issues_; }

 private:
  std::vector<FileIssue> issues_;
};

struct KeyValue {
  std::string key;
  std::string value;
  int line = 0;
};

struct Section {
  std::string type;  // "marker" in [marker m1]
  std::string name;  // "m1" in [marker m1]; empty for [table]
  int line = 0;
  std::vector<KeyValue> entries;
  std::string label() const { return name.empty() ? type : type + " " + name; }
};

class KeyValueDocument {
 public:
  // Parses text; syntax errors are thrown as FileError naming `file_name` and the line.
  static KeyValueDocument parse(const std::string& text, const std::string& file_name);
  static KeyValueDocument load(const std::string& path);

  const std::string& fileName() const { return file_name_; }
  const std::vector<Section>& sections() const { return sections_; }
  std::vector<const Section*> sectionsOfType(const std::string& type) const;

 private:
  std::string file_name_;
  std::vector<Section> sections_;
};

// Reads typed fields from one section and records problems instead of throwing, so that all
// problems of a file are reported together. Call finish() to flag keys that were never read.
class SectionReader {
 public:
  SectionReader(const KeyValueDocument& doc, const Section& section, std::vector<FileIssue>& issues);

  double number(const std::string& key, std::optional<double> fallback = std::nullopt,
                double min = -1e300, double max = 1e300);
  int integer(const std::string& key, std::optional<int> fallback = std::nullopt, int min = -2147483647,
              int max = 2147483647);
  Eigen::Vector2d vec2(const std::string& key, std::optional<Eigen::Vector2d> fallback = std::nullopt);
  Eigen::Vector3d vec3(const std::string& key, std::optional<Eigen::Vector3d> fallback = std::nullopt);
  Eigen::VectorXd numbers(const std::string& key, int count, std::optional<Eigen::VectorXd> fallback = std::nullopt);
  // A range "lo hi" with lo <= hi, clamped inside [min, max].
  Eigen::Vector2d range(const std::string& key, std::optional<Eigen::Vector2d> fallback = std::nullopt,
                        double min = -1e300, double max = 1e300);
  std::string word(const std::string& key, const std::vector<std::string>& choices,
                   std::optional<std::string> fallback = std::nullopt);
  // A point in the lab frame (m), each coordinate within 20 m of the robot's base.
  Eigen::Vector3d position(const std::string& key, std::optional<Eigen::Vector3d> fallback = std::nullopt);
  // An image size "W H" in whole pixels, each within min..max.
  Eigen::Vector2i imageSize(const std::string& key, std::optional<Eigen::Vector2i> fallback = std::nullopt, int min = 16, int max = 4096);
  // Free text of at most max_length characters (a robot's sentence, a step's instruction).
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt, size_t max_length = 2000);
  bool has(const std::string& key) const;
  // The line of `key` (its last occurrence), or the section's own line when it is absent.
  int line(const std::string& key) const;

  void finish();
  void fail(const std::string& key, const std::string& message);

 private:
  const KeyValue* find(const std::string& key);
  std::string fieldName(const std::string& key) const;
  bool parseNumbers(const KeyValue& kv, int count, Eigen::VectorXd& out);

  const KeyValueDocument& doc_;
  const Section& section_;
  std::vector<FileIssue>& issues_;
  std::vector<bool> used_;
};

}  // namespace gazelab
