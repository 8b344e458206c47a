#include "recording/image_file.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "config/key_value_file.h"

namespace gazelab {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) { throw FileError({FileIssue{file, 0, "", message}}); }

std::uint32_t bigEndian(const std::string& b, size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<size_t>(i)]);
  return v;
}

std::uint32_t littleEndian(const std::string& b, size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<size_t>(i)]);
  return v;
}

}  // namespace

std::optional<cv::Size> declaredImageSize(const std::string& b) {
  auto size = [](std::uint32_t w, std::uint32_t h) { return cv::Size(static_cast<int>(std::min<std::uint32_t>(w, 1u << 30)), static_cast<int>(std::min<std::uint32_t>(h, 1u << 30))); };
  if (b.size() >= 24 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && b.compare(12, 4, "IHDR") == 0) return size(bigEndian(b, 16, 4), bigEndian(b, 20, 4));
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    const auto h = static_cast<std::int32_t>(littleEndian(b, 22, 4));
    return size(littleEndian(b, 18, 4), static_cast<std::uint32_t>(h < 0 ? -static_cast<std::int64_t>(h) : h));
  }
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8) {
    // Walk the markers to the first start-of-frame (SOF0-SOF15 but DHT C4, JPG C8, DAC CC).
    size_t i = 2;
    while (i + 9 < b.size()) {
      if (static_cast<unsigned char>(b[i]) != 0xFF) return std::nullopt;
      const unsigned marker = static_cast<unsigned char>(b[i + 1]);
      if (marker == 0xFF) {
        ++i;
        continue;
      }
      const std::uint32_t length = bigEndian(b, i + 2, 2);
      if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) return size(bigEndian(b, i + 7, 2), bigEndian(b, i + 5, 2));
      if (length < 2) return std::nullopt;
      i += 2 + length;
    }
    return std::nullopt;
  }
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') {
    std::istringstream in(b.substr(2, 256));
    long long w = -1, h = -1;
    while (in >> std::ws && in.peek() == '#') in.ignore(256, '\n');
    in >> w;
    while (in >> std::ws && in.peek() == '#') in.ignore(256, '\n');
    in >> h;
    if (w < 0 || h < 0) return std::nullopt;
    return size(static_cast<std::uint32_t>(std::min<long long>(w, 1LL << 30)), static_cast<std::uint32_t>(std::min<long long>(h, 1LL << 30)));
  }
  return std::nullopt;
}

cv::Mat readImageFile(const std::string& path, int flags) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened");
  in.seekg(0, std::ios::end);
  const std::streamoff length = in.tellg();
  in.seekg(0);
  if (length <= 0) fail(path, "is empty");
  if (length > (256LL << 20)) fail(path, "is larger than 256 MB: not a camera image");
  std::vector<unsigned char> bytes(static_cast<size_t>(length));
  in.read(reinterpret_cast<char*>(bytes.data()), length);
  const std::string head(bytes.begin(), bytes.begin() + std::min<std::streamoff>(length, 65536));
  auto judge = [&](cv::Size s) {
    if (s.width < kMinImageSide || s.height < kMinImageSide || s.width > kMaxImageSide || s.height > kMaxImageSide)
      fail(path, "is " + std::to_string(s.width) + "x" + std::to_string(s.height) + " px; GazeLab reads images of " + std::to_string(kMinImageSide) +
                     " to " + std::to_string(kMaxImageSide) + " px a side");
  };
  if (const auto declared = declaredImageSize(head)) judge(*declared);
  const bool jpeg = bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
  const bool png = bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G';
  // Decoders fill what is missing of a cut file with grey and only warn: refuse it here.
  if (jpeg) {
    auto end = bytes.end();
    while (end != bytes.begin() && (*(end - 1) == 0x00 || *(end - 1) == 0x0A || *(end - 1) == 0x0D)) --end;  // padding
    if (end - bytes.begin() < 4 || *(end - 2) != 0xFF || *(end - 1) != 0xD9) fail(path, "is a truncated JPEG (no end-of-image marker)");
  }
  if (png) {
    static const unsigned char kIend[] = {'I', 'E', 'N', 'D'};
    if (std::search(bytes.end() - std::min<std::ptrdiff_t>(64, static_cast<std::ptrdiff_t>(bytes.size())), bytes.end(), std::begin(kIend), std::end(kIend)) == bytes.end())
      fail(path, "is a truncated PNG (no IEND chunk)");
  }
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, flags);
  } catch (const cv::Exception& e) {
    fail(path, "cannot be decoded as an image: " + e.err);
  }
  if (image.empty()) fail(path, "cannot be decoded as an image");
  judge(image.size());
  return image;
}

}  // namespace gazelab
