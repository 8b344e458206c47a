#pragma once
// Poses, rays and angles. Conventions used everywhere in GazeLab:
//  - the lab frame is Baxter's base frame: x forward (towards the participant), y left, z up, metres;
//  - camera frames follow OpenCV: x right, y down, z along the optical axis;
//  - a direction's pan is its azimuth about +z (0 = +x, positive to the left), its tilt the
//    elevation above the xy-plane (positive up); both in radians unless a name says _deg.
#include <Eigen/Geometry>

namespace gazelab {

using Pose = Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

struct Ray {
  Vector3d origin = Vector3d::Zero();
  Vector3d direction = Vector3d::UnitX();  // unit length
};

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

// Unit direction from pan/tilt (radians) and back.
Vector3d directionFromPanTilt(double pan, double tilt);
Vector2d panTiltFromDirection(const Vector3d& direction);

// Angle between two directions, radians, in [0, pi]; robust near 0 and pi.
double angleBetween(const Vector3d& a, const Vector3d& b);

// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

// Pose from translation and roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Pose poseFromXyzRpy(const Vector3d& xyz, const Vector3d& rpy);

// An OpenCV camera frame (z forward, x right, y down) in a body frame that looks along its x
// axis (x forward, y left, z up): the mount of every simulated camera on its joint.
Pose bodyFromOptical();

// A camera pose (camera-to-lab) whose optical axis looks from `eye` at `target`, image "up"
// as close to lab +z as possible.
Pose cameraLookAt(const Vector3d& eye, const Vector3d& target);

// Ray parameter t >= 0 where the ray meets the plane n.x = d, or a negative value if none.
double intersectPlane(const Ray& ray, const Vector3d& normal, double d);

}  // namespace gazelab
