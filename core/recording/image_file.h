#pragma once
// Image files as GazeLab reads them (calibration captures, session frames, photographs): the
// size the file declares is read from its header and judged before anything is decoded, and a
// cut file is refused where decoders would fill the rest with grey and only warn.
//
// Takes a path and OpenCV's imread flags. Refuses (FileError naming the file): a file that
// cannot be opened or is empty, one larger than 256 MB, a declared size outside
// kMinImageSide..kMaxImageSide px a side (read from PNG, JPEG, BMP and PNM headers; other
// formats are judged once decoded), a JPEG without its end-of-image marker, a PNG without its
// IEND chunk, and what cannot be decoded.
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazelab {

constexpr int kMinImageSide = 16;    // below this no board, face or eye can be seen
constexpr int kMaxImageSide = 4096;  // a 4K camera (3840x2160) fits; the lab's own are 1280x1024 at most

cv::Mat readImageFile(const std::string& path, int flags);

// The width and height an image file's header declares (PNG, JPEG, BMP, PNM); nothing for
// another format or a header that does not say.
std::optional<cv::Size> declaredImageSize(const std::string& bytes_head);

}  // namespace gazelab
