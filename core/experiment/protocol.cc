#include "experiment/protocol.h"

#include <cstdlib>
#include <sstream>

#include "config/key_value_file.h"

namespace gazelab {

namespace {

struct ActionName {
  StepAction action;
  const char* name;
};
constexpr ActionName kActions[] = {
    {StepAction::Say, "say"},           {StepAction::Look, "look"},
    {StepAction::RaiseHand, "raise_hand"}, {StepAction::MoveHand, "move_hand"},
    {StepAction::ReachPoints, "reach_points"}, {StepAction::Home, "home"},
    {StepAction::Trajectory, "trajectory"}, {StepAction::ShowFace, "show_face"},
    {StepAction::Ask, "ask"},           {StepAction::Fixate, "fixate"},
    {StepAction::PlaceObjects, "place_objects"}, {StepAction::WalkTo, "walk_to"},
    {StepAction::WaitKey, "wait_key"},  {StepAction::WaitFixation, "wait_fixation"},
    {StepAction::Annotate, "annotate"}, {StepAction::Pause, "pause"},
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool yes(SectionReader& r, const std::string& key, bool fallback) {
  return r.word(key, {"yes", "no"}, std::string(fallback ? "yes" : "no")) == "yes";
}

// A list of words: required and non-empty unless `optional`.
std::vector<std::string> list(SectionReader& r, const std::string& key, bool optional = false) {
  if (optional && !r.has(key)) return {};
  std::vector<std::string> v = words(r.text(key));
  if (v.empty() && r.has(key)) r.fail(key, "needs at least one entry");
  return v;
}

TargetOrder order(SectionReader& r) {
  const std::string o = r.word("order", {"fixed", "random", "counterbalanced"}, std::string("fixed"));
  return o == "random" ? TargetOrder::Random : o == "counterbalanced" ? TargetOrder::Counterbalanced : TargetOrder::Fixed;
}

ProtocolStep readStep(SectionReader& r, const Section& s) {
  ProtocolStep p;
  p.name = s.name;
  p.line = s.line;
  std::vector<std::string> names;
  for (const ActionName& a : kActions) names.push_back(a.name);
  const std::string action = r.word("action", names);
  for (const ActionName& a : kActions)
    if (action == a.name) p.action = a.action;
  auto arm = [&](bool both) {
    p.arm = both ? r.word("arm", {"left", "right", "both"}) : r.word("arm", {"left", "right"});
  };
  auto speed = [&] { p.speed = r.number("speed", 0.3, 0.05, 1.0); };
  switch (p.action) {
    case StepAction::Say:
      p.text = r.text("text");
      p.wait = yes(r, "wait", true);
      break;
    case StepAction::Look:
      p.target = r.text("target");
      break;
    case StepAction::RaiseHand:
      arm(false);
      speed();
      p.wait = yes(r, "wait", true);
      break;
    case StepAction::MoveHand:
      arm(false);
      p.point = r.vec3("to");
      p.hold_s = r.number("hold", 0.0, 0.0, 600.0);
      speed();
      p.calibration = yes(r, "calibration", false);
      break;
    case StepAction::ReachPoints: {
      arm(false);
      p.count = r.integer("count", std::nullopt, 1, 50);
      const Eigen::VectorXd region = r.numbers("region", 6);
      if (region.size() == 6) {
        p.region = region;
        for (int k = 0; k < 3; ++k)
          if (region(2 * k) > region(2 * k + 1)) r.fail("region", "each range is low then high: x0 x1 y0 y1 z0 z1");
      }
      p.min_apart = r.number("min_apart", 0.1, 0.0, 1.0);
      p.hold_s = r.number("hold", std::nullopt, 0.0, 600.0);
      speed();
      p.calibration = yes(r, "calibration", false);
      break;
    }
    case StepAction::Home:
      arm(true);
      speed();
      break;
    case StepAction::Trajectory:
      arm(false);
      r.word("shape", {"figure_eight"});
      p.point = r.vec3("centre");
      p.size = r.vec2("size");
      if (p.size.x() <= 0 || p.size.y() <= 0 || p.size.maxCoeff() > 1.0) r.fail("size", "width and height must be in (0, 1] m");
      p.period_s = r.number("period", 6.0, 2.0, 60.0);
      p.cycles = r.integer("cycles", 1, 1, 20);
      p.calibration = yes(r, "calibration", false);
      break;
    case StepAction::ShowFace:
      p.expression = r.word("expression", {"neutral", "smile", "listen"}, std::string("neutral"));
      break;
    case StepAction::Ask:
      p.text = r.text("text");
      break;
    case StepAction::Fixate:
      p.targets = list(r, "targets");
      p.order = order(r);
      p.text = r.text("instruction", std::string());
      p.until_key = r.word("until", {"key", "seconds"}, std::string("key")) == "key";
      p.hold_s = r.number("hold", p.until_key ? std::optional<double>(0.0) : std::nullopt, 0.0, 600.0);
      p.calibration = yes(r, "calibration", false);
      break;
    case StepAction::PlaceObjects:
      p.objects = list(r, "objects");
      p.markers = list(r, "on");
      p.order = order(r);
      if (!p.objects.empty() && p.objects.size() != p.markers.size()) r.fail("on", "needs one marker per object");
      break;
    case StepAction::WalkTo:
      p.spot = r.text("spot");
      break;
    case StepAction::WaitKey:
      p.text = r.text("prompt", std::string("Press Next to go on"));
      break;
    case StepAction::WaitFixation:
      p.target = r.text("target");
      p.min_s = r.number("min", 1.0, 0.1, 30.0);
      p.timeout_s = r.number("timeout", 10.0, 0.5, 600.0);
      break;
    case StepAction::Annotate:
      p.labels = list(r, "labels");
      if (p.labels.size() > 9) r.fail("labels", "at most 9 (keys 1-9)");
      p.timeout_s = r.number("timeout", 0.0, 0.0, 3600.0);
      break;
    case StepAction::Pause:
      p.hold_s = r.number("seconds", std::nullopt, 0.0, 3600.0);
      break;
  }
  return p;
}

}  // namespace

const char* stepActionName(StepAction a) {
  for (const ActionName& n : kActions)
    if (n.action == a) return n.name;
  return "?";
}

namespace {

Protocol fromDocument(const KeyValueDocument& doc) {
  const std::string& file_name = doc.fileName();
  Protocol p;
  p.file = file_name;
  std::vector<FileIssue> issues;
  int protocols = 0;
  for (const Section& s : doc.sections()) {
    SectionReader r(doc, s, issues);
    if (s.type == "protocol") {
      if (++protocols > 1) issues.push_back({file_name, s.line, "[" + s.label() + "]", "a second [protocol] section"});
      p.name = r.text("name");
      p.title = r.text("title", std::string());
      p.description = r.text("description", std::string());
    } else if (s.type == "step") {
      p.steps.push_back(readStep(r, s));
    } else {
      issues.push_back({file_name, s.line, "[" + s.label() + "]", "unknown section (a protocol has [protocol] and [step NAME] sections)"});
      continue;
    }
    r.finish();
  }
  if (protocols == 0) issues.push_back({file_name, 0, "[protocol]", "missing: the file needs a [protocol] section with its name"});
  if (p.steps.empty()) issues.push_back({file_name, 0, "[step]", "the protocol has no steps"});
  if (!issues.empty()) throw FileError(issues);
  return p;
}

}  // namespace

Protocol parseProtocol(const std::string& text, const std::string& file_name) { return fromDocument(KeyValueDocument::parse(text, file_name)); }

Protocol loadProtocol(const std::string& path) { return fromDocument(KeyValueDocument::load(path)); }

std::string experimentsDirectory() {
  if (const char* env = std::getenv("GAZELAB_EXPERIMENTS"); env && *env) return env;
  return GAZELAB_EXPERIMENTS_DIR;
}

std::string protocolFilePath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.find(".protocol") != std::string::npos) return name_or_path;
  return experimentsDirectory() + "/" + name_or_path + ".protocol";
}

}  // namespace gazelab
