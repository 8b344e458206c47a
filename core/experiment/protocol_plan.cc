#include "experiment/protocol_plan.h"

#include <algorithm>
#include <numeric>

#include "lab/lab_targets.h"
#include "config/key_value_file.h"
#include "util/random.h"

namespace gazelab {

std::vector<int> balancedLatinSquareRow(int n, int row) {
  std::vector<int> first(static_cast<size_t>(n));
  // 0, 1, n-1, 2, n-2, ...: successive differences take every value once.
  for (int j = 0, lo = 1, hi = n - 1; j < n; ++j) first[static_cast<size_t>(j)] = j == 0 ? 0 : (j % 2 == 1 ? lo++ : hi--);
  const int rows = n % 2 == 0 ? n : 2 * n;
  const int r = ((row % rows) + rows) % rows;
  std::vector<int> out(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) out[static_cast<size_t>(j)] = (first[static_cast<size_t>(j)] + r) % n;
  if (r >= n) std::reverse(out.begin(), out.end());  // odd n: the mirrored square balances carry-over
  return out;
}

Eigen::Vector3d greetingHandPoint(Arm arm) { return {0.55, arm == Arm::Left ? 0.45 : -0.45, 0.55}; }

namespace {

Arm armOf(const std::string& s) { return s == "left" ? Arm::Left : Arm::Right; }
std::string handTarget(Arm arm) { return arm == Arm::Left ? "left_hand" : "right_hand"; }

bool reachable(const BaxterKinematics& kin, Arm arm, const Eigen::Vector3d& p) {
  IkOptions o;
  o.orientation = false;
  Pose target = Pose::Identity();
  target.translation() = p;
  const IkResult ik = kin.inverse(arm, target, kBaxterNeutral, o);
  return ik.converged && ik.position_error <= 1e-3;
}

std::vector<int> ordering(TargetOrder order, int n, Random& rng, int participant_number) {
  std::vector<int> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  if (order == TargetOrder::Counterbalanced) return balancedLatinSquareRow(n, participant_number);
  if (order == TargetOrder::Random)
    for (int i = n - 1; i > 0; --i) std::swap(idx[static_cast<size_t>(i)], idx[static_cast<size_t>(rng.uniformInt(0, i))]);
  return idx;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

ProtocolPlan planProtocol(const Protocol& protocol, const LabConfig& lab, const BaxterKinematics& kin, std::uint64_t seed,
                          int participant_number) {
  ProtocolPlan plan;
  plan.protocol = protocol.name;
  plan.file = protocol.file;
  plan.seed = seed;
  plan.participant_number = participant_number;
  std::vector<FileIssue> issues;
  const std::vector<std::string> targets = labTargetNames(lab);
  auto fail = [&](const ProtocolStep& s, const std::string& key, const std::string& message) {
    issues.push_back({protocol.file, s.line, "[step " + s.name + "] " + key, message});
  };
  auto isTarget = [&](const std::string& t) { return t == "free" || std::find(targets.begin(), targets.end(), t) != targets.end(); };
  auto hasObject = [&](const std::string& o) {
    return std::any_of(lab.objects.begin(), lab.objects.end(), [&](const SceneObject& x) { return x.name == o; });
  };
  auto hasMarker = [&](const std::string& m) {
    return std::any_of(lab.markers.begin(), lab.markers.end(), [&](const TableMarker& x) { return "marker:" + x.name == m || x.name == m; });
  };
  const Random root(seed);
  for (const ProtocolStep& s : protocol.steps) {
    Random rng = root.derive(protocol.name + "." + s.name);
    PlannedStep p;
    static_cast<ProtocolStep&>(p) = s;
    p.label = std::string(stepActionName(s.action)) + (s.name.empty() ? "" : " " + s.name);
    p.hand = armOf(s.arm);
    p.both_arms = s.arm == "both";
    switch (s.action) {
      case StepAction::Look:
      case StepAction::WaitFixation:
        if (!isTarget(s.target) || (s.action == StepAction::WaitFixation && s.target == "free")) fail(s, "target", "'" + s.target + "' is not a target of the lab");
        plan.steps.push_back(p);
        break;
      case StepAction::RaiseHand:
        p.point = greetingHandPoint(p.hand);
        if (!reachable(kin, p.hand, p.point)) fail(s, "arm", "the greeting point is out of the " + s.arm + " arm's reach");
        plan.steps.push_back(p);
        break;
      case StepAction::MoveHand:
        if (!reachable(kin, p.hand, p.point)) fail(s, "to", "out of the " + s.arm + " arm's reach");
        if (p.calibration) p.target = handTarget(p.hand);
        plan.steps.push_back(p);
        break;
      case StepAction::ReachPoints: {
        // Random points of the region that the arm reaches, min_apart from each other.
        std::vector<Eigen::Vector3d> points;
        for (int tries = 0; tries < 2000 && static_cast<int>(points.size()) < s.count; ++tries) {
          const Eigen::Vector3d q(rng.uniform(s.region(0), s.region(1)), rng.uniform(s.region(2), s.region(3)), rng.uniform(s.region(4), s.region(5)));
          if (std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& o) { return (o - q).norm() < s.min_apart; })) continue;
          if (reachable(kin, p.hand, q)) points.push_back(q);
        }
        if (static_cast<int>(points.size()) < s.count) {
          fail(s, "region", "holds only " + std::to_string(points.size()) + " reachable points " + std::to_string(s.min_apart) + " m apart, not " +
                                std::to_string(s.count));
          break;
        }
        for (size_t k = 0; k < points.size(); ++k) {
          PlannedStep m = p;
          m.action = StepAction::MoveHand;
          m.point = points[k];
          m.label = "move_hand " + s.name + " (" + std::to_string(k + 1) + " of " + std::to_string(points.size()) + ")";
          if (m.calibration) m.target = handTarget(m.hand);
          plan.steps.push_back(m);
        }
        break;
      }
      case StepAction::Trajectory: {
        const double w = 0.5 * s.size.x(), h = 0.5 * s.size.y();
        for (const Eigen::Vector3d& q : {Eigen::Vector3d(s.point + Eigen::Vector3d(0, w, 0)), Eigen::Vector3d(s.point - Eigen::Vector3d(0, w, 0)),
                                         Eigen::Vector3d(s.point + Eigen::Vector3d(0, 0.7 * w, h)), Eigen::Vector3d(s.point + Eigen::Vector3d(0, -0.7 * w, -h))})
          if (!reachable(kin, p.hand, q)) {
            fail(s, "centre", "the figure eight leaves the " + s.arm + " arm's reach");
            break;
          }
        p.target = handTarget(p.hand);
        plan.steps.push_back(p);
        break;
      }
      case StepAction::Fixate: {
        bool ok = true;
        for (const std::string& t : s.targets)
          if (!isTarget(t) || t == "free") {
            fail(s, "targets", "'" + t + "' is not a target of the lab");
            ok = false;
          }
        if (!ok) break;
        const std::vector<int> order = ordering(s.order, static_cast<int>(s.targets.size()), rng, participant_number);
        for (size_t k = 0; k < order.size(); ++k) {
          PlannedStep f = p;
          f.target = s.targets[static_cast<size_t>(order[k])];
          const std::string short_name = f.target.substr(f.target.find(':') + 1);
          f.text = replaceAll(replaceAll(s.text, "{target}", f.target), "{name}", short_name);
          f.label = "fixate " + f.target + " (" + std::to_string(k + 1) + " of " + std::to_string(order.size()) + ")";
          plan.steps.push_back(f);
        }
        break;
      }
      case StepAction::PlaceObjects: {
        bool ok = true;
        for (const std::string& o : s.objects)
          if (!hasObject(o)) {
            fail(s, "objects", "'" + o + "' is not an object of the lab");
            ok = false;
          }
        for (const std::string& m : s.markers)
          if (!hasMarker(m)) {
            fail(s, "on", "'" + m + "' is not a marker of the lab");
            ok = false;
          }
        if (!ok) break;
        const std::vector<int> order = ordering(s.order, static_cast<int>(s.markers.size()), rng, participant_number);
        for (size_t k = 0; k < s.objects.size(); ++k) {
          std::string m = s.markers[static_cast<size_t>(order[k])];
          if (m.rfind("marker:", 0) != 0) m = "marker:" + m;
          p.placements.emplace_back(s.objects[k], m);
        }
        plan.steps.push_back(p);
        break;
      }
      case StepAction::WalkTo:
        if (std::none_of(lab.floor_spots.begin(), lab.floor_spots.end(), [&](const NamedPoint& x) { return x.name == s.spot; }))
          fail(s, "spot", "'" + s.spot + "' is not a floor spot of the lab");
        plan.steps.push_back(p);
        break;
      default:
        plan.steps.push_back(p);
    }
  }
  if (!issues.empty()) throw FileError(issues);
  return plan;
}

}  // namespace gazelab
