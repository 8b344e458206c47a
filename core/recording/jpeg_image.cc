#include "recording/jpeg_image.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

namespace gazelab {

namespace {

// libjpeg reports errors through error_exit, which by default exits the process: jump back
// to the encoder's caller instead (no C++ object lives across the jump).
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr c) {
  auto* e = reinterpret_cast<ErrorManager*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

}  // namespace

struct JpegWriter::Impl {
  int quality;
  jpeg_compress_struct c;
  ErrorManager err;
  std::vector<unsigned char> rgb_row;  // for a libjpeg without BGR input (not libjpeg-turbo)

  // Encodes into *out (malloc'd by libjpeg, freed by the caller); false with err.message set.
  bool encode(const cv::Mat& image, unsigned char** out, unsigned long* size) {
    if (setjmp(err.jump)) {
      jpeg_abort_compress(&c);
      return false;
    }
    jpeg_mem_dest(&c, out, size);
    c.image_width = static_cast<JDIMENSION>(image.cols);
    c.image_height = static_cast<JDIMENSION>(image.rows);
    const bool colour = image.channels() == 3;
    c.input_components = colour ? 3 : 1;
#ifdef JCS_EXTENSIONS
    c.in_color_space = colour ? JCS_EXT_BGR : JCS_GRAYSCALE;
#else
    c.in_color_space = colour ? JCS_RGB : JCS_GRAYSCALE;
#endif
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, quality, TRUE);
    jpeg_start_compress(&c, TRUE);
    while (c.next_scanline < c.image_height) {
      JSAMPROW row = const_cast<JSAMPROW>(image.ptr(static_cast<int>(c.next_scanline)));
#ifndef JCS_EXTENSIONS
      if (colour) {
        rgb_row.resize(static_cast<size_t>(image.cols) * 3);
        for (int u = 0; u < image.cols; ++u)
          for (int k = 0; k < 3; ++k) rgb_row[static_cast<size_t>(3 * u + k)] = row[3 * u + 2 - k];
        row = rgb_row.data();
      }
#endif
      jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    return true;
  }
};

JpegWriter::JpegWriter(int quality) : impl_(std::make_unique<Impl>()) {
  impl_->quality = quality;
  impl_->c.err = jpeg_std_error(&impl_->err.base);
  impl_->err.base.error_exit = onError;
  jpeg_create_compress(&impl_->c);
}

JpegWriter::~JpegWriter() { jpeg_destroy_compress(&impl_->c); }

void JpegWriter::write(const std::string& path, const cv::Mat& image) {
  if (image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1) || image.empty())
    throw std::invalid_argument(path + ": an 8-bit BGR or grey image is needed");
  unsigned char* data = nullptr;
  unsigned long size = 0;
  const bool ok = impl_->encode(image, &data, &size);
  const std::unique_ptr<unsigned char, void (*)(void*)> owned(data, std::free);
  if (!ok) throw std::runtime_error(path + ": cannot encode image: " + impl_->err.message);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size)) || !out.flush())
    throw std::runtime_error(path + ": cannot write image");
}

}  // namespace gazelab
