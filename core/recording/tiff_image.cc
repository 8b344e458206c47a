// libtiff apart from OpenCV's headers: tiff.h's int64 clashes with OpenCV's deprecated alias.
#include "recording/tiff_image.h"

#include <tiffio.h>
#include <zstd.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace gazelab {

namespace {
constexpr int kRowsPerStrip = 96;  // 16 rows cost a fifth more, the whole image in one strip
constexpr int kZstdLevel = 1;      // lossless at every level; 1 is the fastest that keeps the size
// Matches of at least 7 bytes: in the sensor's noise shorter ones rarely pay for their search
// (a tenth faster, and smaller).
constexpr int kZstdMinMatch = 7;
}  // namespace

struct Tiff16Writer::Impl {
  ZSTD_CCtx* zstd = nullptr;  // null: libtiff has no Zstandard codec, so LZW through libtiff
  std::vector<std::uint16_t> differences;  // a strip after TIFF's horizontal predictor
  std::vector<char> strip;
};

Tiff16Writer::Tiff16Writer() : impl_(std::make_unique<Impl>()) {
  if (!TIFFIsCODECConfigured(COMPRESSION_ZSTD)) return;
  impl_->zstd = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(impl_->zstd, ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(impl_->zstd, ZSTD_c_minMatch, kZstdMinMatch);
}

Tiff16Writer::~Tiff16Writer() { ZSTD_freeCCtx(impl_->zstd); }

void Tiff16Writer::write(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_16UC1 || image.empty()) throw std::invalid_argument(path + ": a 16-bit single-channel image is needed");
  const std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(path.c_str(), "w"), TIFFClose);
  if (!tif) throw std::runtime_error(path + ": cannot write image");
  TIFF* t = tif.get();
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.cols));
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.rows));
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 16);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, impl_->zstd ? COMPRESSION_ZSTD : COMPRESSION_LZW);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, kRowsPerStrip);
  // Each pixel as its difference from its left neighbour (TIFF's predictor 2, which readers
  // undo): the smooth disparity becomes small numbers, a sixth faster to compress.
  if (impl_->zstd) TIFFSetField(t, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
  const size_t row_bytes = static_cast<size_t>(image.cols) * 2;
  for (int r = 0, strip = 0; r < image.rows; r += kRowsPerStrip, ++strip) {
    const int n = std::min(kRowsPerStrip, image.rows - r);
    const size_t bytes = row_bytes * static_cast<size_t>(n);
    tmsize_t written;
    if (impl_->zstd) {
      std::vector<std::uint16_t>& diff = impl_->differences;
      diff.resize(static_cast<size_t>(image.cols) * static_cast<size_t>(n));
      for (int y = 0; y < n; ++y) {
        const std::uint16_t* in = image.ptr<std::uint16_t>(r + y);
        std::uint16_t* out = &diff[static_cast<size_t>(y) * static_cast<size_t>(image.cols)];
        out[0] = in[0];
        for (int u = 1; u < image.cols; ++u) out[u] = static_cast<std::uint16_t>(in[u] - in[u - 1]);  // modulo 2^16, as TIFF's
      }
      impl_->strip.resize(ZSTD_compressBound(bytes));
      const size_t size = ZSTD_compress2(impl_->zstd, impl_->strip.data(), impl_->strip.size(), diff.data(), bytes);
      if (ZSTD_isError(size)) throw std::runtime_error(path + ": cannot compress image: " + ZSTD_getErrorName(size));
      written = TIFFWriteRawStrip(t, static_cast<uint32_t>(strip), impl_->strip.data(), static_cast<tmsize_t>(size));
    } else {
      // Rows of a strip must be contiguous; cv::Mat rows are unless the image is a view.
      const cv::Mat rows = image.rowRange(r, r + n);
      const cv::Mat block = rows.isContinuous() ? rows : rows.clone();
      // libtiff takes a non-const buffer but does not change it when the predictor is off.
      written = TIFFWriteEncodedStrip(t, static_cast<uint32_t>(strip), const_cast<uchar*>(block.data), static_cast<tmsize_t>(bytes));
    }
    if (written < 0) throw std::runtime_error(path + ": cannot write image");
  }
  if (!TIFFFlush(t)) throw std::runtime_error(path + ": cannot write image");
}

}  // namespace gazelab
