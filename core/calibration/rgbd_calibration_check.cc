#include "calibration/rgbd_calibration_check.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "calibration/pose_params.h"
#include "geometry/pose.h"
#include "util/helper_thread.h"

namespace gazelab {

namespace {

std::string format(const char* f, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof text, f, a, b, c);
  return text;
}

// What in the views would leave the depth camera's geometry loose.
std::string likelyCauses(const RgbdCalibration& r) {
  std::vector<std::string> causes;
  if (r.views < 20) causes.push_back(std::to_string(r.views) + " views, too few (20 or more at varied poses)");
  if (r.farthest_board_m < 1.4 * r.nearest_board_m)
    causes.push_back(format("boards at one distance (%.2f-%.2f m; spread them over 0.6 m or more)", r.nearest_board_m, r.farthest_board_m));
  if (r.views_with_ir == 0)
    causes.push_back("no IR corners (the depth camera then rests on the boards' planes alone; add IR images of the board, projector covered)");
  if (causes.empty()) causes.push_back("disparity images that do not belong to their colour images, or a board that is not flat");
  std::string text = "likely: ";
  for (size_t i = 0; i < causes.size(); ++i) text += (i ? "; " : "") + causes[i];
  return text;
}

}  // namespace

std::vector<std::string> rgbdSuspicions(const RgbdCalibration& r, const RgbdPlausibilityLimits& limits) {
  std::vector<std::string> out;
  const CameraModel& d = r.depth;
  const double aspect = d.fy / d.fx;
  if (!(std::abs(aspect - 1.0) <= limits.max_aspect_error))
    out.push_back(format("depth fy/fx = %.4f, %.2f%% from square pixels (a Kinect's IR camera has square pixels)", aspect, 100 * std::abs(aspect - 1.0)));
  const double ox = d.cx - 0.5 * (d.width - 1), oy = d.cy - 0.5 * (d.height - 1);
  if (!(std::hypot(ox, oy) <= limits.max_principal_offset_px))
    out.push_back(format("depth principal point %.1f px from the image centre (%+.1f, %+.1f px)", std::hypot(ox, oy), ox, oy));
  const double deg = rad2deg(Eigen::AngleAxisd(r.depth_to_color.linear()).angle());
  if (!(deg <= limits.max_rotation_deg))
    out.push_back(format("depth-to-colour rotation %.2f deg (a Kinect's IR and colour cameras are parallel to about a degree)", deg));
  const std::string causes = likelyCauses(r);
  for (auto& line : out) line += "; " + causes;
  return out;
}

double SplitHalfRow::sigmas() const {
  const double sd = std::hypot(odd_sd, even_sd);
  if (sd > 0) return std::abs(odd - even) / sd;
  return odd == even ? 0.0 : std::numeric_limits<double>::infinity();
}

bool SplitHalfCheck::agree() const {
  for (const auto& r : rows)
    if (!r.agrees()) return false;
  return !rows.empty();
}

SplitHalfCheck splitHalfCheck(const std::vector<RgbdView>& views, cv::Size color_size, const RgbdCalibrationOptions& options) {
  if (views.size() < 8) throw CalibrationError("the split-half check needs 8 views or more (4 in each half); got " + std::to_string(views.size()));
  std::vector<RgbdView> halves[2];
  for (size_t i = 0; i < views.size(); ++i) halves[i % 2].push_back(views[i]);
  RgbdCalibration r[2];
  auto solve = [&](int h) {
    try {
      r[h] = calibrateRgbd(halves[h], color_size, options);
    } catch (const CalibrationError& e) {
      throw CalibrationError(std::string("split-half check, the ") + (h == 0 ? "odd" : "even") + " views: " + e.what());
    }
  };
  HelperThread helper;
  helper.runBeside([&] { solve(1); }, [&] { solve(0); });

  SplitHalfCheck out;
  out.odd_views = halves[0].size();
  out.even_views = halves[1].size();
  auto row = [&](const char* name, const char* unit, auto&& value, auto&& sd) {
    out.rows.push_back({name, unit, value(r[0]), sd(r[0]), value(r[1]), sd(r[1])});
  };
  const char* intrinsics[4] = {"depth fx", "depth fy", "depth cx", "depth cy"};
  for (size_t k = 0; k < 4; ++k)
    row(intrinsics[k], "px", [k](const RgbdCalibration& c) { return std::array<double, 4>{c.depth.fx, c.depth.fy, c.depth.cx, c.depth.cy}[k]; },
        [k](const RgbdCalibration& c) { return c.stddev.depth_intrinsics[k]; });
  row("c0", "", [](const RgbdCalibration& c) { return c.disparity.c0; }, [](const RgbdCalibration& c) { return c.stddev.disparity[0]; });
  row("c1", "", [](const RgbdCalibration& c) { return c.disparity.c1; }, [](const RgbdCalibration& c) { return c.stddev.disparity[1]; });
  row("alpha1", "", [](const RgbdCalibration& c) { return c.disparity.alpha1; }, [](const RgbdCalibration& c) { return c.stddev.alpha1; });
  const char* rotation[3] = {"rotation x", "rotation y", "rotation z"};
  const char* translation[3] = {"translation x", "translation y", "translation z"};
  for (size_t k = 0; k < 3; ++k)
    row(rotation[k], "rad", [k](const RgbdCalibration& c) { return poseToParams(c.depth_to_color)[k]; },
        [k](const RgbdCalibration& c) { return c.stddev.rotation[k]; });
  for (size_t k = 0; k < 3; ++k)
    row(translation[k], "m", [k](const RgbdCalibration& c) { return c.depth_to_color.translation()[static_cast<Eigen::Index>(k)]; },
        [k](const RgbdCalibration& c) { return c.stddev.translation[k]; });
  return out;
}

}  // namespace gazelab
