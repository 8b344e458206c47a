#include "tracking/chroma_chart.h"

#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "config/lab_config.h"

namespace gazelab {

void ChromaChart::accumulate(const cv::Mat& bgr, const cv::Rect& region) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("chroma chart: samples must be 8-bit colour images");
  const cv::Mat part = region.area() > 0 ? bgr(region & cv::Rect(0, 0, bgr.cols, bgr.rows)) : bgr;
  cv::Mat lab;
  cv::cvtColor(part, lab, cv::COLOR_BGR2Lab);
  for (int y = 0; y < lab.rows; ++y)
    for (const cv::Vec3b& p : cv::Mat_<cv::Vec3b>(lab.row(y))) counts_.at<double>(p[1], p[2]) += 1.0;
  samples_ += lab.total();
  chart_.release();
}

void ChromaChart::finish(double sigma) {
  if (samples_ == 0) throw std::invalid_argument("chroma chart: no skin samples accumulated");
  cv::Mat smooth;
  cv::GaussianBlur(counts_, smooth, cv::Size(0, 0), sigma, sigma, cv::BORDER_CONSTANT);
  double peak = 0;
  cv::minMaxLoc(smooth, nullptr, &peak);
  smooth.convertTo(chart_, CV_32F, 1.0 / peak);
}

cv::Mat ChromaChart::skinTable(double threshold) const {
  cv::Mat table = cv::Mat::zeros(256, 256, CV_8U);
  if (!chart_.empty()) table.setTo(255, chart_ >= threshold);
  return table;
}

void ChromaChart::save(const std::string& path) const {
  if (chart_.empty()) throw FileError({{path, 0, "", "the chroma chart is not finished: nothing to save"}});
  cv::Mat out;
  chart_.convertTo(out, CV_16U, 65535.0);
  const std::string tmp = path + ".part.png";
  bool ok = false;
  try {
    ok = cv::imwrite(tmp, out);
  } catch (const cv::Exception&) {
    ok = false;
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw FileError({{path, 0, "", "cannot be written"}});
  }
}

ChromaChart ChromaChart::load(const std::string& path) {
  const cv::Mat in = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (in.empty()) throw FileError({{path, 0, "", "is not a readable image"}});
  if (in.type() != CV_16UC1 || in.rows != 256 || in.cols != 256)
    throw FileError({{path, 0, "", "a chroma chart is a 256x256 16-bit grey PNG; this is " + std::to_string(in.cols) + "x" +
                                      std::to_string(in.rows) + " of another type"}});
  double peak = 0;
  cv::minMaxLoc(in, nullptr, &peak);
  if (peak == 0) throw FileError({{path, 0, "", "the chroma chart is all zero"}});
  ChromaChart c;
  in.convertTo(c.chart_, CV_32F, 1.0 / peak);
  in.convertTo(c.counts_, CV_64F);
  return c;
}

ChromaChart ChromaChart::defaultChart() { return load(resourceDirectory() + "/tracking/skin_chart.png"); }

}  // namespace gazelab
