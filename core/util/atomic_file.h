#pragma once
// Output files that are whole or absent: written under FILE.part and renamed onto FILE only
// when complete, so that a failed or interrupted run never leaves a half-written result or
// empties a good one that was there before.
#include <cstdio>
#include <string>

namespace gazelab {

// Writes `text` to `path` atomically; a JSON text (`json`) is first cleared of non-finite
// numbers. Throws FileError naming the path when it cannot be written.
void writeTextFile(const std::string& path, const std::string& text, bool json = false);

// A file written a piece at a time (a CSV of tracked frames): stream() is FILE.part, open for
// writing; commit() closes and renames it onto FILE. A file never committed is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws FileError naming the path
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return file_; }
  void commit();  // throws FileError naming the path

 private:
  std::string path_, part_;
  std::FILE* file_ = nullptr;
};

}  // namespace gazelab
