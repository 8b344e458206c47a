#include "tracking/chroma_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "config/key_value_file.h"
#include "config/lab_config.h"
#include "recording/image_file.h"
#include "util/random.h"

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

cv::Point2d ChromaChart::meanChroma() const {
  double n = 0, a = 0, b = 0;
  for (int i = 0; i < 256; ++i) {
    const double* row = counts_.ptr<double>(i);
    for (int j = 0; j < 256; ++j) {
      n += row[j];
      a += i * row[j];
      b += j * row[j];
    }
  }
  return n > 0 ? cv::Point2d(a / n, b / n) : cv::Point2d(128, 128);
}

void ChromaChart::finish(double sigma) {
  if (samples_ == 0) throw std::invalid_argument("chroma chart: no skin samples accumulated");
  // Skin's colours fill a small part of the chart: the blur runs on the samples' bounding box
  // widened by the kernel's radius (OpenCV's, 4 sigma for doubles); the rest stays zero, as the
  // whole chart's blur with zeros beyond its edge would leave it. A participant's chart is
  // trained frame by frame, so this is per frame for a while.
  const int radius = static_cast<int>(std::lround(sigma * 4)) + 1;
  cv::Mat nonzero;
  cv::compare(counts_, 0.0, nonzero, cv::CMP_GT);
  const cv::Rect used = cv::boundingRect(nonzero);
  const cv::Rect crop = cv::Rect(used.x - radius, used.y - radius, used.width + 2 * radius, used.height + 2 * radius) & cv::Rect(0, 0, 256, 256);
  cv::Mat smooth = cv::Mat::zeros(256, 256, CV_64F), part;
  cv::GaussianBlur(counts_(crop).clone(), part, cv::Size(0, 0), sigma, sigma, cv::BORDER_CONSTANT);
  part.copyTo(smooth(crop));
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
  const cv::Mat in = readImageFile(path, cv::IMREAD_UNCHANGED);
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
ChromaChart ChromaChart::publishedChart() { return load(resourceDirectory() + "/tracking/skin_chart_published.png"); }

ChromaChart ChromaChart::unite(const std::vector<ChromaChart>& charts) {
  if (charts.empty()) throw std::invalid_argument("chroma chart: nothing to unite");
  ChromaChart out;
  out.chart_ = cv::Mat::zeros(256, 256, CV_32F);
  for (const ChromaChart& c : charts) {
    if (!c.ready()) throw std::invalid_argument("chroma chart: a chart to unite is not finished");
    out.chart_ = cv::max(out.chart_, c.chart_);
    out.samples_ += c.samples_;
  }
  return out;
}

std::vector<SkinColourMeasurement> loadSkinColourMeasurements(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError({{path, 0, "", "cannot be read"}});
  std::vector<SkinColourMeasurement> out;
  std::vector<FileIssue> issues;
  std::string line;
  static const char* kFields[] = {"L", "a", "b", "sd_L", "sd_a", "sd_b"};
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#' || line.rfind("source,", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() != 7) {
      issues.push_back({path, number, "", "expected 7 fields (source,L,a,b,sd_L,sd_a,sd_b), found " + std::to_string(cells.size())});
      continue;
    }
    SkinColourMeasurement m;
    m.source = cells[0];
    double* values[] = {&m.L, &m.a, &m.b, &m.sd_L, &m.sd_a, &m.sd_b};
    bool ok = true;
    for (int k = 0; k < 6; ++k) {
      char* end = nullptr;
      *values[k] = std::strtod(cells[static_cast<size_t>(k + 1)].c_str(), &end);
      if (end == cells[static_cast<size_t>(k + 1)].c_str() || (k >= 3 && *values[k] < 0)) {
        issues.push_back({path, number, kFields[k], "'" + cells[static_cast<size_t>(k + 1)] + "' is not a " + (k >= 3 ? "spread (>= 0)" : "number")});
        ok = false;
      }
    }
    if (ok) out.push_back(m);
  }
  if (!issues.empty()) throw FileError(issues);
  if (out.empty()) throw FileError({{path, 0, "", "no measurements"}});
  return out;
}

namespace {
double toLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double toSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
}  // namespace

cv::Mat skinColourSamples(const SkinColourMeasurement& m, const std::vector<double>& exposures, int n, std::uint64_t seed) {
  Random rng(seed);
  cv::Mat lab(1, n, CV_32FC3), bgr;
  for (int i = 0; i < n; ++i)
    lab.at<cv::Vec3f>(0, i) = cv::Vec3f(static_cast<float>(std::clamp(rng.normal(m.L, m.sd_L), 1.0, 99.0)), static_cast<float>(rng.normal(m.a, m.sd_a)),
                                        static_cast<float>(rng.normal(m.b, m.sd_b)));
  cv::cvtColor(lab, bgr, cv::COLOR_Lab2BGR);  // float Lab (D65) -> sRGB in 0..1
  cv::Mat out(static_cast<int>(exposures.size()), n, CV_8UC3);
  for (size_t e = 0; e < exposures.size(); ++e)
    for (int i = 0; i < n; ++i) {
      const cv::Vec3f c = bgr.at<cv::Vec3f>(0, i);
      cv::Vec3b& o = out.at<cv::Vec3b>(static_cast<int>(e), i);
      for (int k = 0; k < 3; ++k) o[k] = cv::saturate_cast<uchar>(255.0 * toSrgb(exposures[e] * toLinear(std::clamp(static_cast<double>(c[k]), 0.0, 1.0))));
    }
  return out;
}

}  // namespace gazelab
