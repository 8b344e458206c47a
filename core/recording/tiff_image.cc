// libtiff apart from OpenCV's headers: tiff.h's int64 clashes with OpenCV's deprecated alias.
#include "recording/tiff_image.h"

#include <tiffio.h>
#include <zstd.h>

#include <algorithm>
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

// One strip's samples in TIFF's order (RGB for OpenCV's BGR), as each sample's difference from
// the same sample of its left neighbour (TIFF's predictor 2, which readers undo: smooth images
// become small numbers, a sixth faster to compress) or as they are.
template <typename Sample, int channels>
void stripSamples(const cv::Mat& image, int first_row, int rows, bool differences, std::vector<Sample>& out) {
  const size_t row_samples = static_cast<size_t>(image.cols) * static_cast<size_t>(channels);
  out.resize(row_samples * static_cast<size_t>(rows));
  for (int y = 0; y < rows; ++y) {
    const Sample* in = image.ptr<Sample>(first_row + y);
    Sample* o = &out[static_cast<size_t>(y) * row_samples];
    for (int u = 0; u < image.cols; ++u)
      for (int c = 0; c < channels; ++c) {
        const int k = u * channels + c, src = u * channels + (channels - 1 - c);  // RGB from BGR; grey as it is
        o[k] = static_cast<Sample>(differences && u > 0 ? in[src] - in[src - channels] : in[src]);  // modulo 2^bits, as TIFF's
      }
  }
}

}  // namespace

struct TiffWriter::Impl {
  ZSTD_CCtx* zstd = nullptr;  // null: libtiff has no Zstandard codec, so LZW through libtiff
  std::vector<std::uint16_t> samples16;  // a strip in TIFF's order
  std::vector<std::uint8_t> samples8;
  std::vector<char> strip;
};

TiffWriter::TiffWriter() : impl_(std::make_unique<Impl>()) {
  if (!TIFFIsCODECConfigured(COMPRESSION_ZSTD)) return;
  impl_->zstd = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(impl_->zstd, ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(impl_->zstd, ZSTD_c_minMatch, kZstdMinMatch);
}

TiffWriter::~TiffWriter() { ZSTD_freeCCtx(impl_->zstd); }

void TiffWriter::write(const std::string& path, const cv::Mat& image) {
  const int type = image.type();
  if ((type != CV_16UC1 && type != CV_8UC1 && type != CV_8UC3) || image.empty())
    throw std::invalid_argument(path + ": a 16-bit grey, 8-bit grey or 8-bit BGR image is needed");
  const std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(path.c_str(), "w"), TIFFClose);
  if (!tif) throw std::runtime_error(path + ": cannot write image");
  TIFF* t = tif.get();
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.cols));
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.rows));
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, type == CV_16UC1 ? 16 : 8);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, image.channels());
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, type == CV_8UC3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, impl_->zstd ? COMPRESSION_ZSTD : COMPRESSION_LZW);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, kRowsPerStrip);
  if (impl_->zstd) TIFFSetField(t, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
  const size_t row_bytes = image.cols * image.elemSize();
  for (int r = 0, strip = 0; r < image.rows; r += kRowsPerStrip, ++strip) {
    const int n = std::min(kRowsPerStrip, image.rows - r);
    const size_t bytes = row_bytes * static_cast<size_t>(n);
    // The predictor's differences for Zstandard; for LZW the samples as they are.
    const bool differences = impl_->zstd != nullptr;
    void* samples;
    if (type == CV_16UC1) stripSamples<std::uint16_t, 1>(image, r, n, differences, impl_->samples16), samples = impl_->samples16.data();
    else if (type == CV_8UC1) stripSamples<std::uint8_t, 1>(image, r, n, differences, impl_->samples8), samples = impl_->samples8.data();
    else stripSamples<std::uint8_t, 3>(image, r, n, differences, impl_->samples8), samples = impl_->samples8.data();
    tmsize_t written;
    if (impl_->zstd) {
      impl_->strip.resize(ZSTD_compressBound(bytes));
      const size_t size = ZSTD_compress2(impl_->zstd, impl_->strip.data(), impl_->strip.size(), samples, bytes);
      if (ZSTD_isError(size)) throw std::runtime_error(path + ": cannot compress image: " + ZSTD_getErrorName(size));
      written = TIFFWriteRawStrip(t, static_cast<uint32_t>(strip), impl_->strip.data(), static_cast<tmsize_t>(size));
    } else {
      written = TIFFWriteEncodedStrip(t, static_cast<uint32_t>(strip), samples, static_cast<tmsize_t>(bytes));
    }
    if (written < 0) throw std::runtime_error(path + ": cannot write image");
  }
  if (!TIFFFlush(t)) throw std::runtime_error(path + ": cannot write image");
}

}  // namespace gazelab
