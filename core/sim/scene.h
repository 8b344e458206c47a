#pragma once
// The simulated lab's geometry for rendering: simple primitives (box, ellipsoid, cylinder,
// rectangle) with a colour or a checkerboard pattern, and ray casting against them.
#include <string>
#include <vector>

#include "config/lab_config.h"
#include "geometry/pose.h"

namespace gazelab {

struct Primitive {
  enum class Kind { Box, Ellipsoid, Cylinder, Rect };
  Kind kind = Kind::Box;
  Pose pose = Pose::Identity();     // local -> lab
  Pose inverse = Pose::Identity();  // lab -> local
  Eigen::Vector3d half{0.1, 0.1, 0.1};  // half extents; ellipsoid semi-axes; cylinder (r, r, half height); rect (hx, hy, -)
  Eigen::Vector3d color{0.5, 0.5, 0.5};  // BGR, 0-1
  // Checkerboard on a Rect: squares of `square` metres, `cols` x `rows` squares, a white margin.
  int cols = 0, rows = 0;
  double square = 0;
  std::string name;

  static Primitive make(Kind kind, const Pose& pose, const Eigen::Vector3d& half, const Rgb& rgb, std::string name = {});
  void setPose(const Pose& p) {
    pose = p;
    inverse = p.inverse();
  }
  double boundingRadius() const { return half.norm(); }
};

struct Hit {
  double t = 1e30;  // distance along the unit ray
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // lab frame, facing the ray
  Eigen::Vector3d color = Eigen::Vector3d::Zero();    // albedo, BGR 0-1
  const Primitive* primitive = nullptr;
};

// Nearest hit of the ray with a primitive closer than hit.t; updates hit and returns true.
bool intersect(const Primitive& p, const Ray& ray, Hit& hit);
// The same with the ray already in the primitive's frame (origin o, direction d, both local),
// for callers that cast many rays from one origin and hoist the transform out of their loop.
// surface = false: only hit.t and hit.primitive are set (a depth-only pass needs no shading).
bool intersectLocal(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit, bool surface = true);

struct Lighting {
  Eigen::Vector3d direction = Eigen::Vector3d(-0.3, 0.2, -1.0).normalized();  // unit, towards which the light travels
  double ambient = 0.45, diffuse = 0.6;
  Eigen::Vector3d tint{1.0, 1.0, 1.0};  // BGR white balance
  double shade(const Eigen::Vector3d& normal) const {
    return ambient + diffuse * std::max(0.0, -normal.dot(direction));
  }
};

// The static part of the lab (room, table, markers, objects, screen, distractor, robot body).
std::vector<Primitive> buildStaticScene(const LabConfig& lab);

Eigen::Vector3d toBgr(const Rgb& c);

}  // namespace gazelab
