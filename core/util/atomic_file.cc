#include "util/atomic_file.h"

#include <filesystem>

#include "config/key_value_file.h"
#include "util/json_text.h"

namespace gazelab {

namespace {

[[noreturn]] void cannotWrite(const std::string& path, const std::string& why) { throw FileError({{path, 0, "", "cannot be written: " + why}}); }

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), part_(path_ + ".part") {
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) cannotWrite(path_, "its temporary " + part_ + " cannot be created");
}

AtomicFile::~AtomicFile() {
  if (!file_) return;
  std::fclose(file_);
  std::error_code ec;
  std::filesystem::remove(part_, ec);
}

void AtomicFile::commit() {
  if (!file_) cannotWrite(path_, "committed twice");
  const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code ec;
  if (written && closed) std::filesystem::rename(part_, path_, ec);
  if (!written || !closed || ec) {
    std::filesystem::remove(part_, ec);
    cannotWrite(path_, written && closed ? ec.message() : "the disk refused the data");
  }
}

void writeTextFile(const std::string& path, const std::string& text, bool json) {
  AtomicFile f(path);
  const std::string body = json ? jsonWithoutNonFinite(text) : text;
  if (std::fwrite(body.data(), 1, body.size(), f.stream()) != body.size()) cannotWrite(path, "the disk refused the data");
  f.commit();
}

}  // namespace gazelab
