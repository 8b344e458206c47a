#include "sim/scene.h"

#include <cmath>

namespace gazelab {

Eigen::Vector3d toBgr(const Rgb& c) { return Eigen::Vector3d(c.b, c.g, c.r) / 255.0; }

Primitive Primitive::make(Kind kind, const Pose& pose, const Eigen::Vector3d& half, const Rgb& rgb, std::string name) {
  Primitive p;
  p.kind = kind;
  p.setPose(pose);
  p.half = half;
  p.color = toBgr(rgb);
  p.name = std::move(name);
  return p;
}

namespace {

Pose at(const Eigen::Vector3d& xyz, double yaw = 0.0) { return poseFromXyzRpy(xyz, Eigen::Vector3d(0, 0, yaw)); }

bool solveQuadratic(double a, double b, double c, double& t0, double& t1) {
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  const double q = b < 0 ? -0.5 * (b - s) : -0.5 * (b + s);
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

}  // namespace

bool intersect(const Primitive& p, const Ray& ray, Hit& hit) {
  return intersectLocal(p, p.inverse * ray.origin, p.inverse.linear() * ray.direction, hit);
}

bool intersectLocal(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit, bool surface) {
  constexpr double kEps = 1e-6;
  double t = -1;
  Eigen::Vector3d n_local = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d local_hit;
  switch (p.kind) {
    case Primitive::Kind::Box: {
      double tmin = -1e30, tmax = 1e30;
      int axis_min = 0;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(d(i)) < 1e-12) {
          if (std::abs(o(i)) > p.half(i)) return false;
          continue;
        }
        const double inv = 1.0 / d(i);
        double t1 = (-p.half(i) - o(i)) * inv, t2 = (p.half(i) - o(i)) * inv;
        if (t1 > t2) std::swap(t1, t2);
        if (t1 > tmin) {
          tmin = t1;
          axis_min = i;
        }
        tmax = std::min(tmax, t2);
        if (tmin > tmax) return false;
      }
      if (tmin > kEps) t = tmin;
      else return false;  // inside the box: rooms are built of slabs, never entered
      n_local = Eigen::Vector3d::Zero();
      n_local(axis_min) = d(axis_min) > 0 ? -1.0 : 1.0;
      break;
    }
    case Primitive::Kind::Ellipsoid: {
      const Eigen::Vector3d os = o.cwiseQuotient(p.half), ds = d.cwiseQuotient(p.half);
      double t0, t1;
      if (!solveQuadratic(ds.squaredNorm(), 2 * os.dot(ds), os.squaredNorm() - 1, t0, t1)) return false;
      t = t0 > kEps ? t0 : (t1 > kEps ? t1 : -1);
      if (t < 0 || t >= hit.t) return false;  // before the normal: occluded hits cost no sqrt
      if (!surface) break;
      local_hit = o + t * d;
      n_local = local_hit.cwiseQuotient(p.half.cwiseProduct(p.half)).normalized();
      break;
    }
    case Primitive::Kind::Cylinder: {
      const double r = p.half.x(), h = p.half.z();
      const double qa = d.x() * d.x() + d.y() * d.y(), qb = 2 * (o.x() * d.x() + o.y() * d.y()), qc = o.x() * o.x() + o.y() * o.y() - r * r;
      double best = 1e30;
      bool side = false, entry = false;
      if (qa > 1e-12) {
        // A ray that misses the infinite cylinder misses its caps too (most rays of a region),
        // and every hit of the finite one lies at or beyond the infinite one's entry t0.
        double t0, t1;
        if (!solveQuadratic(qa, qb, qc, t0, t1) || t1 <= kEps || t0 >= hit.t) return false;
        if (t0 > kEps && std::abs(o.z() + t0 * d.z()) <= h) {
          best = t0;
          side = entry = true;  // entering through the side: nothing of the cylinder is nearer
        } else if (std::abs(o.z() + t1 * d.z()) <= h) {
          best = t1;
          side = true;  // a cap may still come first
        }
      } else if (qc > 0) {
        return false;  // parallel to the axis, outside the radius
      }
      if (!entry && std::abs(d.z()) > 1e-12) {
        const double inv = 1.0 / d.z();
        for (double zc : {-h, h}) {
          const double tc = (zc - o.z()) * inv;
          const double x = o.x() + tc * d.x(), y = o.y() + tc * d.y();
          if (tc > kEps && tc < best && x * x + y * y <= r * r) {
            best = tc;
            side = false;
          }
        }
      }
      if (best >= hit.t) return false;  // missed, or behind what was already hit
      t = best;
      if (!surface) break;
      if (side) {
        const Eigen::Vector3d q = o + t * d;
        n_local = Eigen::Vector3d(q.x(), q.y(), 0).normalized();
      } else {
        n_local = Eigen::Vector3d(0, 0, o.z() + t * d.z() > 0 ? 1 : -1);
      }
      break;
    }
    case Primitive::Kind::Rect: {
      if (std::abs(d.z()) < 1e-12) return false;
      t = -o.z() / d.z();
      if (t <= kEps) return false;
      local_hit = o + t * d;
      if (std::abs(local_hit.x()) > p.half.x() || std::abs(local_hit.y()) > p.half.y()) return false;
      n_local = Eigen::Vector3d(0, 0, d.z() > 0 ? -1 : 1);
      break;
    }
  }
  if (t >= hit.t) return false;
  hit.t = t;
  hit.primitive = &p;
  if (!surface) return true;
  if (n_local.dot(d) > 0) n_local = -n_local;  // face the ray (a rotation keeps the sign)
  hit.normal = p.pose.linear() * n_local;
  hit.color = p.color;
  if (p.kind == Primitive::Kind::Rect && p.cols > 0) {
    // Checkerboard centred on the rectangle; squares alternate starting black at a corner.
    const double u = local_hit.x() / p.square + 0.5 * p.cols, v = local_hit.y() / p.square + 0.5 * p.rows;
    if (u >= 0 && v >= 0 && u < p.cols && v < p.rows) {
      const bool black = ((static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) & 1) == 0;
      hit.color = black ? Eigen::Vector3d(0.08, 0.08, 0.08) : Eigen::Vector3d(0.92, 0.92, 0.92);
    } else {
      hit.color = Eigen::Vector3d(0.92, 0.92, 0.92);
    }
  }
  return true;
}

std::vector<Primitive> buildStaticScene(const LabConfig& lab) {
  using K = Primitive::Kind;
  std::vector<Primitive> s;
  const double fz = lab.floor_z;
  const Eigen::Vector2d room = lab.room_size;
  const double cx = 1.0;  // room centred a metre in front of the robot
  const double height = 3.0;
  s.push_back(Primitive::make(K::Box, at({cx, 0, fz - 0.05}), {room.x() / 2, room.y() / 2, 0.05}, lab.floor_color, "floor"));
  s.push_back(Primitive::make(K::Box, at({cx, 0, fz + height + 0.05}), {room.x() / 2, room.y() / 2, 0.05}, {200, 200, 200}, "ceiling"));
  s.push_back(Primitive::make(K::Box, at({cx + room.x() / 2 + 0.05, 0, fz + height / 2}), {0.05, room.y() / 2, height / 2}, lab.wall_color, "wall_front"));
  s.push_back(Primitive::make(K::Box, at({cx - room.x() / 2 - 0.05, 0, fz + height / 2}), {0.05, room.y() / 2, height / 2}, lab.wall_color, "wall_back"));
  const Rgb side_wall{lab.wall_color.r * 0.92, lab.wall_color.g * 0.95, lab.wall_color.b * 0.97};
  s.push_back(Primitive::make(K::Box, at({cx, room.y() / 2 + 0.05, fz + height / 2}), {room.x() / 2, 0.05, height / 2}, side_wall, "wall_left"));
  s.push_back(Primitive::make(K::Box, at({cx, -room.y() / 2 - 0.05, fz + height / 2}), {room.x() / 2, 0.05, height / 2}, side_wall, "wall_right"));

  // Table: a top slab and four legs.
  const Eigen::Vector3d tc = lab.table_center;
  s.push_back(Primitive::make(K::Box, at(tc - Eigen::Vector3d(0, 0, 0.02)), {lab.table_size.x() / 2, lab.table_size.y() / 2, 0.02}, lab.table_color, "table"));
  for (int i = 0; i < 4; ++i) {
    const double lx = (i & 1 ? 1 : -1) * (lab.table_size.x() / 2 - 0.05), ly = (i & 2 ? 1 : -1) * (lab.table_size.y() / 2 - 0.05);
    const double leg_h = tc.z() - 0.04 - fz;
    s.push_back(Primitive::make(K::Box, at({tc.x() + lx, tc.y() + ly, fz + leg_h / 2}), {0.025, 0.025, leg_h / 2}, {120, 110, 100}, "table_leg"));
  }
  for (const auto& m : lab.markers) {
    auto p = Primitive::make(K::Cylinder, at(m.position), {m.radius, m.radius, 0.0015}, m.color, "marker:" + m.name);
    s.push_back(p);
  }
  for (const auto& o : lab.objects) {
    const K kind = o.shape == "ball" ? K::Ellipsoid : (o.shape == "cylinder" ? K::Cylinder : K::Box);
    Eigen::Vector3d half = o.size / 2;
    if (kind == K::Cylinder) half.y() = half.x();
    s.push_back(Primitive::make(kind, at(o.position), half, o.color, "object:" + o.name));
  }
  // Screen: a dark frame with a lit picture, facing along its yaw.
  const Pose screen = poseFromXyzRpy(lab.screen_center, {0, 0, lab.screen_yaw}) * poseFromXyzRpy({0, 0, 0}, {0, kPi / 2, 0});
  s.push_back(Primitive::make(K::Rect, screen, {lab.screen_size.y() / 2, lab.screen_size.x() / 2, 0}, {40, 70, 110}, "screen"));
  // The skin-coloured distractor: a poster on a stand, facing the robot.
  const Pose poster = at(lab.distractor_center, 0.0) * poseFromXyzRpy({0, 0, 0}, {0, kPi / 2, 0});
  s.push_back(Primitive::make(K::Rect, poster, {lab.distractor_size.y() / 2, lab.distractor_size.x() / 2, 0}, lab.distractor_color, "distractor"));
  // Baxter's body: torso and pedestal (the arms and head move and are drawn each frame).
  s.push_back(Primitive::make(K::Box, at({-0.05, 0, 0.25}), {0.16, 0.16, 0.35}, {60, 60, 62}, "robot_torso"));
  s.push_back(Primitive::make(K::Cylinder, at({-0.05, 0, fz + (0.0 - 0.1 - fz) / 2}), {0.14, 0.14, (0.0 - 0.1 - fz) / 2}, {50, 50, 52}, "robot_pedestal"));
  return s;
}

}  // namespace gazelab
