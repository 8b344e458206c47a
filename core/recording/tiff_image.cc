// libtiff apart from OpenCV's headers: tiff.h's int64 clashes with OpenCV's deprecated alias.
#include "recording/tiff_image.h"

#include <tiffio.h>

#include <memory>
#include <stdexcept>

namespace gazelab {

void writeTiff16(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_16UC1 || image.empty()) throw std::invalid_argument(path + ": a 16-bit single-channel image is needed");
  const std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(path.c_str(), "w"), TIFFClose);
  if (!tif) throw std::runtime_error(path + ": cannot write image");
  constexpr int kRowsPerStrip = 96;  // 1.5 ms a frame; 16 rows 1.8 ms, the whole image in one strip 5 ms
  const bool zstd = TIFFIsCODECConfigured(COMPRESSION_ZSTD);
  TIFF* t = tif.get();
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.cols));
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.rows));
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 16);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, zstd ? COMPRESSION_ZSTD : COMPRESSION_LZW);
  if (zstd) TIFFSetField(t, TIFFTAG_ZSTD_LEVEL, 1);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, kRowsPerStrip);
  for (int r = 0, strip = 0; r < image.rows; r += kRowsPerStrip, ++strip) {
    const int n = std::min(kRowsPerStrip, image.rows - r);
    // libtiff takes a non-const buffer but does not change it when the predictor is off.
    if (TIFFWriteEncodedStrip(t, static_cast<uint32_t>(strip), const_cast<uchar*>(image.ptr(r)), static_cast<tmsize_t>(n) * image.cols * 2) < 0)
      throw std::runtime_error(path + ": cannot write image");
  }
  if (!TIFFFlush(t)) throw std::runtime_error(path + ": cannot write image");
}

}  // namespace gazelab
