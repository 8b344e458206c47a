#pragma once
// Seeded mutations of a good input file, for the tests that every reader survives bad input:
// lines deleted, duplicated and swapped; numbers replaced by huge, negative, NaN, hex and empty
// values; truncations; binary garbage. Each mutant is written to a file and handed to the
// reader, which must return or refuse with a message naming the file, within a time bound.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gazelab::testing {

// A file's bytes, as the good input to mutate.
inline std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string mutate(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> lines;
  {
    size_t start = 0;
    for (size_t i = 0; i <= text.size(); ++i)
      if (i == text.size() || text[i] == '\n') {
        lines.push_back(text.substr(start, i - start));
        start = i + 1;
      }
  }
  auto pick = [&](size_t n) { return static_cast<size_t>(rng() % std::max<size_t>(n, 1)); };
  auto join = [&] {
    std::string out;
    for (size_t i = 0; i < lines.size(); ++i) out += lines[i] + (i + 1 < lines.size() ? "\n" : "");
    return out;
  };
  static const char* kNumbers[] = {"1e308", "-1e308", "9.2e18", "-9.2e18", "nan", "-nan", "inf", "0x1F", "0x7fffffff", "2147483648", "-2147483649",
                                   "", "-1", "0", "-0.0", "1e-320", "640.5", "99999999999999999999", "+", "1e", "--3", "0.0.0"};
  switch (rng() % 8) {
    case 0:  // delete a line
      if (!lines.empty()) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())));
      return join();
    case 1: {  // duplicate a line
      const size_t i = pick(lines.size());
      if (!lines.empty()) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
      return join();
    }
    case 2:  // swap two lines
      if (lines.size() > 1) std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
      return join();
    case 3:
    case 4: {  // a number replaced
      static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
      std::vector<std::pair<size_t, size_t>> spans;
      for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
        spans.emplace_back(static_cast<size_t>(it->position()), static_cast<size_t>(it->length()));
      if (spans.empty()) return text + "\n1e308";
      const auto [at, length] = spans[pick(spans.size())];
      return text.substr(0, at) + kNumbers[pick(std::size(kNumbers))] + text.substr(at + length);
    }
    case 5:  // truncated
      return text.substr(0, pick(text.size()));
    case 6: {  // binary garbage inserted
      std::string garbage;
      for (size_t i = 0, n = 1 + pick(64); i < n; ++i) garbage += static_cast<char>(rng() & 0xFF);
      const size_t at = pick(text.size() + 1);
      return text.substr(0, at) + garbage + text.substr(at);
    }
    default: {  // a long line (a text field of 100 KB)
      const size_t i = pick(lines.size());
      if (!lines.empty()) lines[i] += std::string(100000, 'a');
      return join();
    }
  }
}

struct MutationCounts {
  int tried = 0, refused = 0, accepted = 0;
};

// Writes `count` mutants of `good` to `path` one after another and calls `read(path)` on each:
// it must return (accepted) or throw a std::exception whose message holds `must_name` (by
// default `path`'s file name; a session's reader may name another of its files, so there the
// session's folder) (refused), each within `bound_s` seconds. A crash ends the test binary,
// which fails the test.
inline MutationCounts runMutations(const std::string& good, const std::filesystem::path& path, int count, std::uint64_t seed,
                                   const std::function<void(const std::string&)>& read, std::string must_name = {}, double bound_s = 10.0) {
  std::mt19937_64 rng(seed);
  MutationCounts c;
  const std::string name = must_name.empty() ? path.filename().string() : must_name;
  for (int k = 0; k < count; ++k) {
    const std::string mutant = mutate(good, rng);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << mutant;
    const auto t0 = std::chrono::steady_clock::now();
    ++c.tried;
    try {
      read(path.string());
      ++c.accepted;
    } catch (const std::exception& e) {
      ++c.refused;
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << "mutant " << k << " refused without naming " << name << ": " << what.substr(0, 400);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, bound_s) << "mutant " << k << " took " << s << " s: a hang";
  }
  return c;
}

}  // namespace gazelab::testing
