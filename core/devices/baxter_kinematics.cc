#include "devices/baxter_kinematics.h"

#include <algorithm>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <random>
#include <stdexcept>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>

namespace gazelab {

const char* armName(Arm arm) { return arm == Arm::Left ? "left" : "right"; }

namespace {

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

Pose toPose(const KDL::Frame& f) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = f.M(r, c);
    p.translation()(r) = f.p(r);
  }
  return p;
}

// The chain of joints from `root` to `tip`, each URDF joint becoming one KDL segment.
KDL::Chain buildChain(const urdf::ModelInterface& model, const std::string& root, const std::string& tip,
                      JointLimits* limits) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (auto link = model.getLink(tip); link && link->name != root; link = link->getParent()) {
    if (!link->parent_joint) throw std::runtime_error("URDF: no path from " + root + " to " + tip);
    joints.push_back(link->parent_joint);
  }
  std::reverse(joints.begin(), joints.end());
  KDL::Chain chain;
  int index = 0;
  for (const auto& j : joints) {
    const KDL::Frame origin = toKdl(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
      const KDL::Vector axis(j->axis.x, j->axis.y, j->axis.z);
      chain.addSegment(KDL::Segment(j->child_link_name, KDL::Joint(j->name, origin.p, origin.M * axis, KDL::Joint::RotAxis), origin));
      if (limits && index < 7 && j->limits) {
        limits->lower[index] = j->limits->lower;
        limits->upper[index] = j->limits->upper;
        limits->velocity[index] = j->limits->velocity;
      }
      ++index;
    } else {
      chain.addSegment(KDL::Segment(j->child_link_name, KDL::Joint(j->name, KDL::Joint::None), origin));
    }
  }
  return chain;
}

Eigen::Matrix<double, 6, 1> poseError(const Pose& target, const Pose& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

}  // namespace

struct BaxterKinematics::Impl {
  urdf::ModelInterfaceSharedPtr model;
  KDL::Chain arm[2];
  JointLimits limits[2];
  KDL::Chain head_camera, screen;
};

BaxterKinematics::BaxterKinematics(const std::string& urdf_path) : impl_(std::make_unique<Impl>()) {
  impl_->model = urdf::parseURDFFile(urdf_path);
  if (!impl_->model) throw std::runtime_error(urdf_path + ": cannot read the robot's URDF");
  try {
    for (Arm a : {Arm::Left, Arm::Right}) {
      const int i = static_cast<int>(a);
      impl_->arm[i] = buildChain(*impl_->model, "base", std::string(armName(a)) + "_gripper", &impl_->limits[i]);
      if (impl_->arm[i].getNrOfJoints() != 7)
        throw std::runtime_error(std::string("the ") + armName(a) + " arm does not have 7 joints");
    }
    impl_->head_camera = buildChain(*impl_->model, "base", "head_camera", nullptr);
    impl_->screen = buildChain(*impl_->model, "base", "screen", nullptr);
  } catch (const std::exception& e) {
    throw std::runtime_error(urdf_path + ": " + e.what());
  }
  if (auto j = impl_->model->getJoint("head_pan"); j && j->limits) {
    head_pan_lower_ = j->limits->lower;
    head_pan_upper_ = j->limits->upper;
  }
}

BaxterKinematics::~BaxterKinematics() = default;

const JointLimits& BaxterKinematics::limits(Arm arm) const { return impl_->limits[static_cast<int>(arm)]; }

ArmJoints BaxterKinematics::clampToLimits(Arm arm, const ArmJoints& q) const {
  const JointLimits& l = limits(arm);
  ArmJoints out;
  for (int i = 0; i < 7; ++i) out[i] = std::clamp(q[i], l.lower[i], l.upper[i]);
  return out;
}

Pose BaxterKinematics::forward(Arm arm, const ArmJoints& q) const {
  const KDL::Chain& chain = impl_->arm[static_cast<int>(arm)];
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray jq(7);
  for (int i = 0; i < 7; ++i) jq(i) = q[i];
  KDL::Frame f;
  fk.JntToCart(jq, f);
  return toPose(f);
}

std::array<Vector3d, 8> BaxterKinematics::jointPositions(Arm arm, const ArmJoints& q) const {
  const KDL::Chain& chain = impl_->arm[static_cast<int>(arm)];
  std::array<Vector3d, 8> out;
  KDL::Frame f = KDL::Frame::Identity();
  int joint = 0, k = 0;
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const bool moving = seg.getJoint().getType() != KDL::Joint::None;
    if (moving && k < 7) {
      const KDL::Vector p = f * seg.getJoint().JointOrigin();  // the joint's axis point
      out[k++] = Vector3d(p.x(), p.y(), p.z());
    }
    f = f * seg.pose(moving ? q[joint++] : 0.0);
  }
  out[7] = toPose(f).translation();
  return out;
}

IkResult BaxterKinematics::inverse(Arm arm, const Pose& target, const ArmJoints& seed, const IkOptions& o) const {
  const int ai = static_cast<int>(arm);
  const KDL::Chain& chain = impl_->arm[ai];
  const JointLimits& lim = impl_->limits[ai];
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  std::mt19937 rng(o.seed);

  IkResult best;
  best.position_error = best.orientation_error = 1e9;
  ArmJoints start = clampToLimits(arm, seed);
  for (int attempt = 0; attempt <= o.restarts; ++attempt) {
    KDL::JntArray q(7);
    for (int i = 0; i < 7; ++i) q(i) = start[i];
    IkResult r;
    for (int it = 0; it < o.max_iterations; ++it) {
      KDL::Frame f;
      fk.JntToCart(q, f);
      Eigen::Matrix<double, 6, 1> e = poseError(target, toPose(f));
      r.position_error = e.head<3>().norm();
      r.orientation_error = e.tail<3>().norm();
      r.iterations = it;
      if (r.position_error < o.position_tolerance && (!o.orientation || r.orientation_error < o.orientation_tolerance)) {
        r.converged = true;
        break;
      }
      KDL::Jacobian jac(7);
      jac_solver.JntToJac(q, jac);
      Eigen::MatrixXd J = jac.data;
      if (!o.orientation) {
        J = J.topRows(3).eval();
        e.tail<3>().setZero();
      }
      const Eigen::VectorXd err = o.orientation ? Eigen::VectorXd(e) : Eigen::VectorXd(e.head<3>());
      // Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e, with the step kept small.
      // Damping fades as the error shrinks: robust far away, quadratic convergence near the goal.
      const double lambda = o.damping * std::min(1.0, 10.0 * err.norm());
      const Eigen::MatrixXd JJt = J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
      Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(err);
      const double n = dq.norm();
      if (n > 0.3) dq *= 0.3 / n;
      for (int i = 0; i < 7; ++i) q(i) = std::clamp(q(i) + dq(i), lim.lower[i], lim.upper[i]);
    }
    for (int i = 0; i < 7; ++i) r.joints[i] = q(i);
    if (r.converged) return r;
    if (r.position_error + r.orientation_error < best.position_error + best.orientation_error) best = r;
    for (int i = 0; i < 7; ++i) start[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
  }
  return best;
}

Pose BaxterKinematics::headCameraPose(double head_pan) const {
  KDL::ChainFkSolverPos_recursive fk(impl_->head_camera);
  KDL::JntArray q(impl_->head_camera.getNrOfJoints());
  if (q.rows() > 0) q(0) = head_pan;
  KDL::Frame f;
  fk.JntToCart(q, f);
  return toPose(f);
}

Pose BaxterKinematics::screenPose(double head_pan) const {
  KDL::ChainFkSolverPos_recursive fk(impl_->screen);
  KDL::JntArray q(impl_->screen.getNrOfJoints());
  if (q.rows() > 0) q(0) = head_pan;
  KDL::Frame f;
  fk.JntToCart(q, f);
  return toPose(f);
}

std::optional<ArmJoints> BaxterKinematics::reach(Arm arm, const Vector3d& position, const ArmJoints& seed) const {
  IkOptions o;
  o.orientation = false;
  Pose target = Pose::Identity();
  target.translation() = position;
  const IkResult ik = inverse(arm, target, seed, o);
  if (!ik.converged || ik.position_error > 1e-3) return std::nullopt;
  return ik.joints;
}

}  // namespace gazelab
