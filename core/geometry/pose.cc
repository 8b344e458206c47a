#include "geometry/pose.h"

#include <cmath>

namespace gazelab {

Vector3d directionFromPanTilt(double pan, double tilt) {
  return {std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), std::sin(tilt)};
}

Vector2d panTiltFromDirection(const Vector3d& d) {
  const Vector3d u = d.normalized();
  return {std::atan2(u.y(), u.x()), std::atan2(u.z(), std::hypot(u.x(), u.y()))};
}

double angleBetween(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0) a += 2.0 * kPi;
  return a - kPi;
}

Pose poseFromXyzRpy(const Vector3d& xyz, const Vector3d& rpy) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = xyz;
  return p;
}

Pose bodyFromOptical() {
  Pose p = Pose::Identity();
  p.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return p;
}

Pose cameraLookAt(const Vector3d& eye, const Vector3d& target) {
  const Vector3d z = (target - eye).normalized();
  Vector3d up = Vector3d::UnitZ();
  if (std::abs(z.dot(up)) > 0.999) up = Vector3d::UnitX();
  const Vector3d x = z.cross(up).normalized();  // image right
  const Vector3d y = z.cross(x);                // image down
  Pose p = Pose::Identity();
  p.linear().col(0) = x;
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  p.translation() = eye;
  return p;
}

double intersectPlane(const Ray& ray, const Vector3d& normal, double d) {
  const double denom = normal.dot(ray.direction);
  if (std::abs(denom) < 1e-12) return -1.0;
  return (d - normal.dot(ray.origin)) / denom;
}

}  // namespace gazelab
