#include "util/text_file.h"

#include <fstream>

#include "config/key_value_file.h"

namespace gazelab {

std::string readTextFile(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError({{path, 0, "", "cannot be opened"}});
  // Read a piece at a time up to one byte past the limit, which tells a file at the limit from a
  // larger one without asking its size (a pipe has none).
  std::string text;
  char piece[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(piece, sizeof piece);
    text.append(piece, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw FileError({{path, 0, "", "cannot be read"}});
  if (text.size() > max_bytes) throw FileError({{path, 0, "", "is larger than " + std::to_string(max_bytes >> 20) + " MB: not " + what}});
  return text;
}

}  // namespace gazelab
