#include "sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace gazelab {

namespace {

// Per-frame geometry of the participant in the head frame, computed once per render.
struct ParticipantGeometry {
  Pose head, head_inv;
  Eigen::Vector3d eye[2];      // eyeball centres, head frame
  Eigen::Vector3d optical[2];  // optical axes, head frame
  Pose torso;
  Eigen::Vector3d neck_center;
  Primitive torso_box, neck;
  double cos_iris = 0, cos_pupil = 0;
  const ParticipantTraits* t = nullptr;
  const ParticipantState* s = nullptr;
};

ParticipantGeometry makeGeometry(const ParticipantTraits& t, const ParticipantState& s) {
  ParticipantGeometry g;
  g.t = &t;
  g.s = &s;
  g.head = s.headPose();
  g.head_inv = g.head.inverse();
  for (int i = 0; i < 2; ++i) {
    g.eye[i] = g.head_inv * s.eyeCenter(t, i);
    g.optical[i] = g.head_inv.linear() * s.opticalAxis(t, i);
  }
  g.cos_iris = std::cos(std::asin(t.iris_radius / t.eyeball_radius));
  g.cos_pupil = std::cos(std::asin(t.pupil_radius / t.eyeball_radius));
  g.neck_center = s.head_position - Eigen::Vector3d(0, 0, t.head_semi_axes.z() + 0.02);
  const double body_yaw = s.head_pan - 0.3 * wrapAngle(s.head_pan - kPi);  // the body turns less than the head
  g.torso = poseFromXyzRpy(s.head_position - Eigen::Vector3d(0, 0, t.head_semi_axes.z() + 0.07 + 0.30), {0, 0, body_yaw});
  g.torso_box = Primitive::make(Primitive::Kind::Box, g.torso, {0.11, 0.20, 0.30}, t.shirt);
  g.neck = Primitive::make(Primitive::Kind::Cylinder, poseFromXyzRpy(g.neck_center, {0, 0, 0}), {0.05, 0.05, 0.06},
                           Rgb{t.skin.r * 0.7, t.skin.g * 0.7, t.skin.b * 0.7});
  return g;
}

// A ray in the head's frame: one origin per frame, a direction per pixel.
struct ParticipantRay {
  Eigen::Vector3d o_head, d_head;
  Eigen::Vector3d o_scaled;  // o_head over the head's semi-axes
  double c_scaled = 0;       // |o_scaled|^2 - 1
};

// The head with its features; the neck and the torso are primitives of their own.
// Without `surface` (a depth image), only the distance: no normal, colour or features.
bool hitParticipantGeometry(const ParticipantGeometry& g, const ParticipantRay& r, Hit& hit, bool surface) {
  const ParticipantTraits& t = *g.t;
  // Head ellipsoid, in the head frame.
  const Eigen::Vector3d& o = r.o_head;
  const Eigen::Vector3d& d = r.d_head;
  const Eigen::Vector3d& a = t.head_semi_axes;
  const Eigen::Vector3d ds = d.cwiseQuotient(a);
  const double A = ds.squaredNorm(), B = 2 * r.o_scaled.dot(ds), C = r.c_scaled;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return false;
  const double th = (-B - std::sqrt(disc)) / (2 * A);
  if (th <= 1e-6 || th >= hit.t) return false;
  const Eigen::Vector3d p = o + th * d;
  Eigen::Vector3d n_local = surface ? p.cwiseQuotient(a.cwiseProduct(a)).normalized() : Eigen::Vector3d::UnitX();
  Eigen::Vector3d color = toBgr(t.skin);
  double t_hit = th;

  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d& c = g.eye[i];
    const double dy = p.y() - c.y(), dz = p.z() - c.z();
    const double upper = -0.0045 + 0.0105 * g.s->eyelid;  // upper eyelid falls in a blink
    const double half_width = 0.0145;
    const double lower = -0.0048;
    // Almond-shaped opening: narrower towards the corners.
    const double taper = 1.0 - (dy / half_width) * (dy / half_width);
    if (p.x() > 0 && std::abs(dy) < half_width && dz < upper * taper && dz > lower * taper) {
      // Through the opening onto the eyeball.
      const Eigen::Vector3d oc = o - c;
      const double b = oc.dot(d), cc = oc.squaredNorm() - t.eyeball_radius * t.eyeball_radius;
      const double de = b * b - cc;
      if (de >= 0) {
        const double te = -b - std::sqrt(de);
        if (te > 1e-6 && te < hit.t) {
          t_hit = te;
          const Eigen::Vector3d w = (o + te * d - c).normalized();
          n_local = w;
          const double cos_t = w.dot(g.optical[i]);
          if (cos_t > g.cos_pupil) color = Eigen::Vector3d(0.03, 0.03, 0.03);
          else if (cos_t > g.cos_iris) {
            const double s = (cos_t - g.cos_iris) / (g.cos_pupil - g.cos_iris);  // 0 at the limbus
            color = toBgr(t.iris) * (0.55 + 0.45 * std::min(1.0, 3.0 * s));
          } else {
            color = Eigen::Vector3d(0.86, 0.88, 0.93);
          }
          break;
        }
      }
      color = toBgr(t.skin) * 0.3;  // socket seen past the eyeball's edge
      break;
    }
    // Eyebrows.
    if (p.x() > 0 && std::abs(dy) < 0.019 && dz > 0.013 && dz < 0.019 - 0.004 * std::abs(dy) / 0.019) color = toBgr(t.hair) * 0.9;
  }
  hit.t = t_hit;
  hit.primitive = nullptr;
  if (!surface) return true;
  if (p.x() > 0 && std::abs(p.y()) < 0.022 && p.z() > -0.060 + 0.012 * (p.y() / 0.022) * (p.y() / 0.022) && p.z() < -0.048)
    color = toBgr(t.lips);
  if (isHairOnHead(p)) color = toBgr(t.hair);

  if (n_local.dot(d) > 0) n_local = -n_local;  // face the ray
  hit.normal = g.head.linear() * n_local;
  hit.color = color;
  return true;
}

inline cv::Vec3b shadeToBgr(const Hit& h, const Lighting& light) {
  const double s = light.shade(h.normal);
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) out[c] = cv::saturate_cast<uchar>(255.0 * h.color(c) * s * light.tint(c));
  return out;
}

// A box seen from outside by rays from one origin: intersectLocal's slab test with the
// origin's terms hoisted, and each face's shade (constant on a face) computed once. The
// torso alone is half of the pixels a frame casts again.
class BoxCaster {
 public:
  BoxCaster(const Primitive& box, const Eigen::Vector3d& origin_local, const Lighting& light)
      : box_(box), origin_(origin_local), light_(light) {
    for (int i = 0; i < 3; ++i) {
      lo_[i] = -box.half(i) - origin_local(i);
      hi_[i] = box.half(i) - origin_local(i);
    }
    for (int face = 0; face < 6; ++face) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n(face / 2) = face % 2 ? 1.0 : -1.0;  // even: the ray runs along +axis and enters the -axis face
      Hit h;
      h.normal = box.pose.linear() * n;
      h.color = box.color;
      bgr_[face] = shadeToBgr(h, light);
    }
  }
  // The entry distance if the ray (local frame) enters the box nearer than t_max, else -1; *bgr
  // (when given) receives the shaded colour there. Without branches on the ray, with the slab
  // test's arithmetic (so its distances): a region's rays miss and hit in no pattern a branch
  // predictor learns.
  double cast(const Eigen::Vector3d& d, double t_max, cv::Vec3b* bgr) const {
    constexpr double kEps = 1e-6;
    if (std::abs(d.x()) < 1e-12 || std::abs(d.y()) < 1e-12 || std::abs(d.z()) < 1e-12) {
      // Parallel to a face's plane: intersectLocal has the special case.
      Hit h;
      h.t = t_max;
      if (!intersectLocal(box_, origin_, d, h, bgr != nullptr)) return -1;
      if (bgr) *bgr = shadeToBgr(h, light_);
      return h.t;
    }
    double entry[3], exit[3];
    for (int i = 0; i < 3; ++i) {
      const double inv = 1.0 / d(i);
      const double t1 = lo_[i] * inv, t2 = hi_[i] * inv;
      entry[i] = std::min(t1, t2);
      exit[i] = std::max(t1, t2);
    }
    double tmin = entry[0];
    int axis_min = 0;
    if (entry[1] > tmin) tmin = entry[1], axis_min = 1;
    if (entry[2] > tmin) tmin = entry[2], axis_min = 2;
    const double tmax = std::min(exit[0], std::min(exit[1], exit[2]));
    if (tmin > tmax || tmin <= kEps || tmin >= t_max) return -1;
    if (bgr) *bgr = bgr_[2 * axis_min + (d(axis_min) > 0 ? 0 : 1)];
    return tmin;
  }

 private:
  const Primitive& box_;
  const Eigen::Vector3d origin_;
  const Lighting& light_;
  double lo_[3], hi_[3];
  cv::Vec3b bgr_[6];  // by entry face: 2 axis + (0 entering its -face, 1 its +face)
};

// The half extents, in its own frame, of a box holding all of a primitive that rays can meet
// (a rectangle's thickness a millimetre), with a percent of slack.
Eigen::Vector3d castBounds(const Primitive& p) {
  const Eigen::Vector3d half = p.kind == Primitive::Kind::Rect ? Eigen::Vector3d(p.half.x(), p.half.y(), 1e-3) : p.half;
  return half * 1.01;
}

}  // namespace

ViewRenderer::ViewRenderer(const CameraModel& model) : model_(model) {
  rays_.resize(static_cast<size_t>(model.width) * model.height);
  x_over_z_.resize(rays_.size());
  ray_z_.resize(rays_.size());
  col_min_.assign(static_cast<size_t>(model.width), 1e30);
  col_max_.assign(static_cast<size_t>(model.width), -1e30);
  row_min_.assign(static_cast<size_t>(model.height), 1e30);
  row_max_.assign(static_cast<size_t>(model.height), -1e30);
  rays_ = model.pixelRays();
  for (int v = 0; v < model.height; ++v)
    for (int u = 0; u < model.width; ++u) {
      const Eigen::Vector3d& r = rays_[static_cast<size_t>(v) * model.width + u];
      x_over_z_[static_cast<size_t>(v) * model.width + u] = r.x() / r.z();
      ray_z_[static_cast<size_t>(v) * model.width + u] = static_cast<float>(r.z());
      // Half a pixel of slack on each side: a box edge inside a pixel still claims it.
      const double sx = 0.5 / model.fx * 1.5, sy = 0.5 / model.fy * 1.5;
      const size_t su = static_cast<size_t>(u), sv = static_cast<size_t>(v);
      col_min_[su] = std::min(col_min_[su], r.x() / r.z() - sx);
      col_max_[su] = std::max(col_max_[su], r.x() / r.z() + sx);
      row_min_[sv] = std::min(row_min_[sv], r.y() / r.z() - sy);
      row_max_[sv] = std::max(row_max_[sv], r.y() / r.z() + sy);
    }
}

std::vector<cv::Rect> disjointRowSpans(const std::vector<cv::Rect>& boxes) {
  std::vector<cv::Rect> out;
  if (boxes.empty()) return out;
  int v0 = boxes[0].y, v1 = boxes[0].y + boxes[0].height;
  for (const cv::Rect& b : boxes) v0 = std::min(v0, b.y), v1 = std::max(v1, b.y + b.height);
  std::vector<std::pair<int, int>> spans;
  for (int v = v0; v < v1; ++v) {
    spans.clear();
    for (const cv::Rect& b : boxes)
      if (!b.empty() && v >= b.y && v < b.y + b.height) spans.emplace_back(b.x, b.x + b.width);
    std::sort(spans.begin(), spans.end());
    for (size_t i = 0; i < spans.size();) {
      int a = spans[i].first, e = spans[i].second;
      for (++i; i < spans.size() && spans[i].first <= e; ++i) e = std::max(e, spans[i].second);
      out.emplace_back(a, v, e - a, 1);
    }
  }
  return out;
}

void ViewRenderer::setPose(const Pose& camera_to_lab) {
  if (!camera_to_lab.isApprox(pose_, 1e-12)) cache_valid_ = false;
  pose_ = camera_to_lab;
}

void ViewRenderer::cacheStatic(const std::vector<Primitive>& scene, const Lighting& light) {
  static_color_.create(model_.height, model_.width, CV_8UC3);
  static_range_.create(model_.height, model_.width, CV_32F);
  const Eigen::Matrix3d R = pose_.linear();
  Ray ray;
  ray.origin = pose_.translation();
  // Primitive by primitive over the pixels its outline may cover, keeping each pixel's nearest
  // (the first of equals, as in scene order); then each pixel's colour from its nearest alone.
  const size_t n = rays_.size();
  std::vector<double> nearest_t(n, 1e30);
  std::vector<int> nearest(n, -1);
  // A box's colour is its face's shade, known where the ray enters it: the room's slabs and the
  // table, most of the static pixels, need no second intersection.
  std::vector<cv::Vec3b> nearest_bgr(n);
  std::vector<std::pair<int, int>> spans;
  for (size_t i = 0; i < scene.size(); ++i) {
    const Primitive& p = scene[i];
    const Eigen::Vector3d half = castBounds(p);
    const cv::Rect box = projectBox(p.pose, half);
    if (box.empty()) continue;
    projectBoxSpans(p.pose, half, box, spans);
    // intersect()'s transforms, with the origin's hoisted: the same rays to the last bit.
    const Eigen::Vector3d o = p.inverse * ray.origin;
    const Eigen::Matrix3d to_local = p.inverse.linear();
    std::optional<BoxCaster> box_caster;
    if (p.kind == Primitive::Kind::Box) box_caster.emplace(p, o, light);
    for (int v = box.y; v < box.y + box.height; ++v) {
      const auto [u_first, u_last] = spans[static_cast<size_t>(v - box.y)];
      for (int u = u_first; u <= u_last; ++u) {
        const size_t k = static_cast<size_t>(v) * model_.width + u;
        const Eigen::Vector3d direction = R * rays_[k];
        if (box_caster) {
          const double t = box_caster->cast(to_local * direction, nearest_t[k], &nearest_bgr[k]);
          if (t >= 0) {
            nearest_t[k] = t;
            nearest[k] = static_cast<int>(i);
          }
          continue;
        }
        Hit hit;
        hit.t = nearest_t[k];
        if (intersectLocal(p, o, to_local * direction, hit, false)) {
          nearest_t[k] = hit.t;
          nearest[k] = static_cast<int>(i);
        }
      }
    }
  }
  for (int v = 0; v < model_.height; ++v) {
    auto* crow = static_color_.ptr<cv::Vec3b>(v);
    auto* rrow = static_range_.ptr<float>(v);
    for (int u = 0; u < model_.width; ++u) {
      const size_t k = static_cast<size_t>(v) * model_.width + u;
      if (nearest[k] >= 0 && scene[static_cast<size_t>(nearest[k])].kind == Primitive::Kind::Box) {
        crow[u] = nearest_bgr[k];
        rrow[u] = static_cast<float>(nearest_t[k]);
        continue;
      }
      Hit hit;
      if (nearest[k] >= 0) {
        ray.direction = R * rays_[k];
        intersect(scene[static_cast<size_t>(nearest[k])], ray, hit);
      }
      if (hit.t < 1e29) {
        crow[u] = shadeToBgr(hit, light);
        rrow[u] = static_cast<float>(hit.t);
      } else {
        crow[u] = cv::Vec3b(0, 0, 0);
        rrow[u] = 0.f;
      }
    }
  }
  static_z_.create(model_.height, model_.width, CV_32F);
  for (int v = 0; v < model_.height; ++v)
    for (int u = 0; u < model_.width; ++u)
      static_z_.at<float>(v, u) = static_range_.at<float>(v, u) * ray_z_[static_cast<size_t>(v) * model_.width + u];
  static_range_.copyTo(range_);
  cache_valid_ = true;
}

cv::Rect ViewRenderer::projectBox(const Pose& box_to_lab, const Eigen::Vector3d& half) const {
  constexpr double kNear = 0.02;
  const Pose to_cam = pose_.inverse() * box_to_lab;
  Eigen::Vector3d c[8];
  for (int i = 0; i < 8; ++i)
    c[i] = to_cam * Eigen::Vector3d((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  auto add = [&](const Eigen::Vector3d& p) {
    x0 = std::min(x0, p.x() / p.z()); x1 = std::max(x1, p.x() / p.z());
    y0 = std::min(y0, p.y() / p.z()); y1 = std::max(y1, p.y() / p.z());
  };
  for (int i = 0; i < 8; ++i) {
    if (c[i].z() >= kNear) add(c[i]);
    for (int bit : {1, 2, 4}) {  // edges crossing the near plane contribute their crossing point
      const int j = i ^ bit;
      if (j < i) continue;
      if ((c[i].z() - kNear) * (c[j].z() - kNear) < 0) {
        const double t = (kNear - c[i].z()) / (c[j].z() - c[i].z());
        add(c[i] + t * (c[j] - c[i]));
      }
    }
  }
  if (x0 > x1) return {};
  int u0 = model_.width, u1 = -1, v0 = model_.height, v1 = -1;
  for (int u = 0; u < model_.width; ++u)
    if (col_max_[static_cast<size_t>(u)] >= x0 && col_min_[static_cast<size_t>(u)] <= x1) { u0 = std::min(u0, u); u1 = u; }
  for (int v = 0; v < model_.height; ++v)
    if (row_max_[static_cast<size_t>(v)] >= y0 && row_min_[static_cast<size_t>(v)] <= y1) { v0 = std::min(v0, v); v1 = v; }
  if (u1 < u0 || v1 < v0) return {};
  return cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
}

void ViewRenderer::projectBoxSpans(const Pose& box_to_lab, const Eigen::Vector3d& half, const cv::Rect& box,
                                   std::vector<std::pair<int, int>>& spans) const {
  constexpr double kNear = 0.02;
  spans.assign(static_cast<size_t>(std::max(box.height, 0)), {box.x, box.x + box.width - 1});
  if (box.empty()) return;
  const Pose to_cam = pose_.inverse() * box_to_lab;
  Eigen::Vector2d pts[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c = to_cam * Eigen::Vector3d((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
    if (c.z() < kNear) return;  // reaches behind the camera: the box's whole rows
    pts[i] = c.head<2>() / c.z();
  }
  // The outline: the convex hull of the corners' images (Andrew's monotone chain).
  std::sort(pts, pts + 8, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Eigen::Vector2d hull[16];
  int k = 0;
  for (int i = 0; i < 8; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (int i = 6, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  const int n = k - 1;  // the last point is the first
  const double sx = 0.5 / model_.fx * 1.5;  // the half-pixel slack of the column bounds
  for (int v = box.y; v < box.y + box.height; ++v) {
    // The outline's x extent over the normalised y of this row's pixels.
    const double ya = row_min_[static_cast<size_t>(v)], yb = row_max_[static_cast<size_t>(v)];
    double x0 = 1e30, x1 = -1e30;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = hull[i];
      const Eigen::Vector2d& b = hull[i + 1];
      if (a.y() >= ya && a.y() <= yb) x0 = std::min(x0, a.x()), x1 = std::max(x1, a.x());
      for (double y : {ya, yb})
        if ((a.y() - y) * (b.y() - y) < 0) {
          const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
          x0 = std::min(x0, x), x1 = std::max(x1, x);
        }
    }
    auto& span = spans[static_cast<size_t>(v - box.y)];
    if (x0 > x1) {
      span = {box.x, box.x - 1};  // nothing of it in this row
      continue;
    }
    // The row's rays run left to right in x: the first and last pixel within the extent, by
    // bisection (a slanting link's span is a small part of its box's width).
    const double* x = &x_over_z_[static_cast<size_t>(v) * model_.width];
    auto firstAtLeast = [&](double bound) {  // the first u of the box with x(u) >= bound
      int lo = box.x, hi = box.x + box.width;
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (x[mid] < bound) lo = mid + 1;
        else hi = mid;
      }
      return lo;
    };
    auto lastAtMost = [&](double bound) {  // the last u of the box with x(u) <= bound
      int lo = box.x - 1, hi = box.x + box.width - 1;
      while (lo < hi) {
        const int mid = (lo + hi + 1) / 2;
        if (x[mid] > bound) hi = mid - 1;
        else lo = mid;
      }
      return lo;
    };
    span = {firstAtLeast(x0 - sx), lastAtMost(x1 + sx)};
  }
}

void ViewRenderer::render(const std::vector<Primitive>& static_scene, const DynamicScene& dyn, const Lighting& light,
                          cv::Mat* color, cv::Mat* depth_z, std::vector<cv::Rect>* recast) {
  if (!cache_valid_) cacheStatic(static_scene, light);
  if (color) static_color_.copyTo(*color);

  ParticipantGeometry geom;
  const bool person = dyn.participant && dyn.traits;
  if (person) geom = makeGeometry(*dyn.traits, *dyn.participant);

  // Regions to cast again: each moving thing's projected bounding sphere.
  struct Region {
    cv::Rect box;
    int part;  // -1 participant's head, -2 torso, -3 neck, else index into parts
    std::vector<std::pair<int, int>> spans;  // per row of box: the pixels cast
  };
  std::vector<Region> regions;
  auto add = [&](const Pose& pose, const Eigen::Vector3d& half, int part) {
    Region& r = regions.emplace_back();
    r.box = projectBox(pose, half);
    r.part = part;
    projectBoxSpans(pose, half, r.box, r.spans);
  };
  if (person) {
    // Only rays that meet the head's ellipsoid can meet its eyes: its box in the head's frame.
    add(geom.head, dyn.traits->head_semi_axes * 1.01, -1);
    add(geom.neck.pose, geom.neck.half * 1.01, -3);
    add(geom.torso, {0.115, 0.205, 0.305}, -2);
  }
  for (size_t i = 0; i < dyn.parts.size(); ++i) {
    const Primitive& p = dyn.parts[i];
    add(p.pose, castBounds(p), static_cast<int>(i));
  }

  const Eigen::Matrix3d R = pose_.linear();
  Ray ray;
  ray.origin = pose_.translation();
  for (const Region& reg : regions) {
    if (reg.box.empty()) continue;
    const bool board = reg.part >= 0 && dyn.parts[static_cast<size_t>(reg.part)].cols > 0 && dyn.antialias_boards && color;
    // Rays of one region share an origin: move it, and the camera's rotation, into the frame of
    // what the region holds once, so each pixel costs one 3x3 product per frame it is tested in.
    const Primitive& part = reg.part >= 0 ? dyn.parts[static_cast<size_t>(reg.part)] : (reg.part == -3 ? geom.neck : geom.torso_box);
    const Eigen::Vector3d o_part = part.inverse * ray.origin;
    const Eigen::Matrix3d M_part = part.inverse.linear() * R;
    ParticipantRay pr;
    Eigen::Matrix3d M_head = Eigen::Matrix3d::Identity();
    // Nothing of the region is nearer than `near`: a pixel whose lab is nearer keeps it.
    double near = (part.pose.translation() - ray.origin).norm() - part.half.norm();
    if (reg.part == -1) {
      pr.o_head = geom.head_inv * ray.origin;
      pr.o_scaled = pr.o_head.cwiseQuotient(dyn.traits->head_semi_axes);
      pr.c_scaled = pr.o_scaled.squaredNorm() - 1;
      M_head = geom.head_inv.linear() * R;
      // The eyeballs bulge out of the ellipsoid by less than the margin.
      near = (geom.head.translation() - ray.origin).norm() - dyn.traits->head_semi_axes.maxCoeff() - 0.02;
    }
    std::optional<BoxCaster> box_caster;
    if (reg.part != -1 && part.kind == Primitive::Kind::Box) box_caster.emplace(part, o_part, light);
    for (int v = reg.box.y; v < reg.box.y + reg.box.height; ++v) {
      float* rrow = range_.ptr<float>(v);
      const auto [u_first, u_last] = reg.spans[static_cast<size_t>(v - reg.box.y)];
      cv::Vec3b* crow = color ? color->ptr<cv::Vec3b>(v) : nullptr;
      for (int u = u_first; u <= u_last; ++u) {
        if (rrow[u] > 0 && rrow[u] < near) continue;  // behind the lab's nearer surface
        const Eigen::Vector3d& ray_cam = rays_[static_cast<size_t>(v) * model_.width + u];
        if (box_caster) {
          const double t = box_caster->cast(M_part * ray_cam, rrow[u] > 0 ? rrow[u] : 1e30, crow ? &crow[u] : nullptr);
          if (t >= 0) rrow[u] = static_cast<float>(t);
          continue;
        }
        Hit hit;
        hit.t = rrow[u] > 0 ? rrow[u] : 1e30;
        bool got = false;
        if (reg.part == -1) {
          pr.d_head = M_head * ray_cam;
          got = hitParticipantGeometry(geom, pr, hit, color != nullptr);
        } else {
          got = intersectLocal(part, o_part, M_part * ray_cam, hit, color != nullptr);
          if (got && reg.part < 0) hit.primitive = nullptr;
        }
        if (!got) continue;
        rrow[u] = static_cast<float>(hit.t);
        if (!color) continue;
        if (board) {
          // 4x4 supersampling: the corners of a board must land with sub-pixel accuracy.
          Eigen::Vector3d acc = Eigen::Vector3d::Zero();
          int n = 0;
          constexpr int kSamples = 4;
          for (int iy = 0; iy < kSamples; ++iy)
            for (int ix = 0; ix < kSamples; ++ix) {
              const double sx = (ix + 0.5) / kSamples - 0.5, sy = (iy + 0.5) / kSamples - 0.5;  // sub-pixel offsets
              // Sub-pixel rays interpolated from the neighbours' (the distortion is smooth).
              const size_t i0 = static_cast<size_t>(v) * model_.width + u;
              const size_t iu = u + 1 < model_.width ? i0 + 1 : i0 - 1, iv = v + 1 < model_.height ? i0 + model_.width : i0 - model_.width;
              const double fu = (u + 1 < model_.width ? 1.0 : -1.0) * sx, fv = (v + 1 < model_.height ? 1.0 : -1.0) * sy;
              const Eigen::Vector3d r = rays_[i0] + fu * (rays_[iu] - rays_[i0]) + fv * (rays_[iv] - rays_[i0]);
              Ray sub{ray.origin, R * r.normalized()};
              Hit sh;
              if (intersect(part, sub, sh)) {
                acc += sh.color * light.shade(sh.normal);
                ++n;
              } else {
                acc += Eigen::Vector3d(color->at<cv::Vec3b>(v, u)[0], color->at<cv::Vec3b>(v, u)[1], color->at<cv::Vec3b>(v, u)[2]) / 255.0;
                ++n;
              }
            }
          acc /= n;
          for (int c = 0; c < 3; ++c) color->at<cv::Vec3b>(v, u)[c] = cv::saturate_cast<uchar>(255.0 * acc(c) * light.tint(c));
        } else {
          color->at<cv::Vec3b>(v, u) = shadeToBgr(hit, light);
        }
      }
    }
  }
  // The regions overlap (an arm's links, the head over the torso): each pixel once from here on.
  std::vector<cv::Rect> boxes;
  for (const Region& reg : regions)
    if (!reg.box.empty()) boxes.push_back(reg.box);
  const std::vector<cv::Rect> rows = disjointRowSpans(boxes);
  if (depth_z) {
    // Depth is the static lab's except where something moved.
    static_z_.copyTo(*depth_z);
    for (const cv::Rect& row : rows) {
      const float* r = range_.ptr<float>(row.y);
      float* z = depth_z->ptr<float>(row.y);
      const float* ray_z = &ray_z_[static_cast<size_t>(row.y) * model_.width];
      for (int u = row.x; u < row.x + row.width; ++u) z[u] = r[u] * ray_z[u];
    }
  }
  for (const cv::Rect& row : rows) static_range_(row).copyTo(range_(row));  // back to the static lab for the next frame
  if (recast) *recast = rows;
}

}  // namespace gazelab
