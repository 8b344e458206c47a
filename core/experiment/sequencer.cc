#include "experiment/sequencer.h"

#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace gazelab {

namespace {

// A face for Baxter's screen (1024x600): eyes and a mouth, as simple as a lab's stimulus.
cv::Mat drawFace(const std::string& expression) {
  cv::Mat img(600, 1024, CV_8UC3, cv::Scalar(235, 225, 215));
  for (int side : {-1, 1}) {
    cv::ellipse(img, cv::Point(512 + side * 190, 250), cv::Size(70, 85), 0, 0, 360, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(img, cv::Point(512 + side * 190, 262), 36, cv::Scalar(90, 60, 30), cv::FILLED, cv::LINE_AA);
    cv::circle(img, cv::Point(512 + side * 190, 262), 16, cv::Scalar(10, 10, 10), cv::FILLED, cv::LINE_AA);
  }
  if (expression == "smile") cv::ellipse(img, cv::Point(512, 420), cv::Size(150, 70), 0, 10, 170, cv::Scalar(40, 40, 150), 14, cv::LINE_AA);
  else if (expression == "listen") cv::ellipse(img, cv::Point(512, 450), cv::Size(40, 30), 0, 0, 360, cv::Scalar(40, 40, 150), 10, cv::LINE_AA);
  else cv::line(img, cv::Point(400, 450), cv::Point(624, 450), cv::Scalar(40, 40, 150), 14, cv::LINE_AA);
  return img;
}

std::string ns(TimestampNs t) { return std::to_string(t); }

}  // namespace

const char* keyWaitName(KeyWait w) {
  switch (w) {
    case KeyWait::None: return "none";
    case KeyWait::Fixation: return "fixation";
    case KeyWait::Answer: return "answer";
    case KeyWait::Arrival: return "arrival";
    case KeyWait::Placement: return "placement";
    case KeyWait::Prompt: return "prompt";
    case KeyWait::Annotation: return "annotation";
  }
  return "?";
}

Sequencer::Sequencer(ProtocolPlan plan, ProtocolWorld& world, EventSink events, const SequencerOptions& options)
    : plan_(std::move(plan)), world_(world), events_(std::move(events)), options_(options) {}

double Sequencer::speechSeconds(const std::string& sentence) const {
  std::istringstream in(sentence);
  int n = 0;
  for (std::string w; in >> w;) ++n;
  return options_.speech_pause_s + options_.speech_s_per_word * n;
}

double Sequencer::progress() const {
  return plan_.steps.empty() ? 1.0 : static_cast<double>(index_) / static_cast<double>(plan_.steps.size());
}

void Sequencer::logEvent(TimestampNs stamp, const std::string& kind, const std::string& detail) {
  if (events_) events_(stamp, kind, detail);
}

void Sequencer::ask(TimestampNs now, const std::string& target) {
  world_.lookAt(target);
  asked_target_ = target;
  logEvent(now, "instruction", "look " + target);
}

void Sequencer::start(TimestampNs now) {
  if (state_ != SequencerState::Ready) return;
  now_ = now;
  state_ = SequencerState::Running;
  logEvent(now, "protocol_start", plan_.protocol + " seed " + std::to_string(plan_.seed) + " participant_number " + std::to_string(plan_.participant_number) +
                                  " steps " + std::to_string(plan_.steps.size()));
  index_ = 0;
  if (plan_.steps.empty()) {
    state_ = SequencerState::Finished;
    status_ = "finished";
    logEvent(now, "protocol_end", status_);
    return;
  }
  beginStep(now);
  update(now);
}

void Sequencer::update(TimestampNs now) {
  now_ = now;
  // Steps that end at once (look, show_face, a say that does not wait) chain in one update.
  for (int guard = 0; guard < 1000 && state_ == SequencerState::Running && runStep(now); ++guard) {
  }
}

void Sequencer::key(OperatorKey k, TimestampNs now, int label) {
  now_ = now;
  switch (k) {
    case OperatorKey::Next:
      logEvent(now, "key", std::string("next ") + keyWaitName(waitingFor()));
      if (waitingFor() != KeyWait::None) {
        next_pressed_ = true;
        update(now);
      }
      break;
    case OperatorKey::Stop:
      logEvent(now, "key", "stop");
      abort(now, "aborted by the operator");
      break;
    case OperatorKey::Pause:
      if (state_ != SequencerState::Running) return;
      world_.robot().stop();
      state_ = SequencerState::Paused;
      paused_at_ = now;
      logEvent(now, "pause", plan_.steps[static_cast<size_t>(index_)].label);
      break;
    case OperatorKey::Resume:
      if (state_ != SequencerState::Paused) return;
      state_ = SequencerState::Running;
      logEvent(now, "resume", "the step starts again: " + plan_.steps[static_cast<size_t>(index_)].label);
      beginStep(now);
      update(now);
      break;
    case OperatorKey::Label: {
      const PlannedStep& s = plan_.steps[std::min(static_cast<size_t>(index_), plan_.steps.size() - 1)];
      if (waitingFor() == KeyWait::Annotation && label >= 1 && label <= static_cast<int>(s.labels.size()))
        logEvent(now, "annotation", s.labels[static_cast<size_t>(label - 1)]);
      break;
    }
  }
}

void Sequencer::gazeSample(const GazeSample& sample) {
  if (state_ != SequencerState::Running || index_ >= static_cast<int>(plan_.steps.size())) return;
  const PlannedStep& s = plan_.steps[static_cast<size_t>(index_)];
  if (s.action != StepAction::WaitFixation) return;
  fixation_.add(sample);
}

void Sequencer::abort(TimestampNs now, const std::string& why) {
  if (done()) return;
  world_.robot().stop();
  if (state_ != SequencerState::Ready && index_ < static_cast<int>(plan_.steps.size()))
    logEvent(now, "step_end", std::to_string(index_) + " aborted");
  state_ = SequencerState::Aborted;
  status_ = why;
  logEvent(now, "protocol_end", "aborted: " + why);
}

void Sequencer::window(const char* kind, const std::string& target, TimestampNs from, TimestampNs to, bool calibration) {
  const TimestampNs trim = fromSeconds(options_.calibration_trim_s);
  if (to - from <= 2 * trim) return;  // too short to keep anything
  logEvent(to, kind, target + " " + ns(from + trim) + " " + ns(to - trim) + (calibration ? " calibration" : " test"));
}

void Sequencer::beginStep(TimestampNs now) {
  const PlannedStep& s = plan_.steps[static_cast<size_t>(index_)];
  step_start_ = phase_start_ = now;
  phase_ = 0;
  wait_ = KeyWait::None;
  next_pressed_ = false;
  fixation_.reset(s.action == StepAction::WaitFixation ? s.target : std::string(), s.min_s);
  logEvent(now, "step_start", std::to_string(index_) + " " + s.label);
  Robot& robot = world_.robot();
  auto command = [&](bool ok) {
    if (!ok) abort(now, "step " + std::to_string(index_) + " (" + s.label + "): the robot refused the motion");
  };
  switch (s.action) {
    case StepAction::Say:
    case StepAction::Ask:
      robot.say(s.text);
      logEvent(now, "say", s.text);
      break;
    case StepAction::Fixate:
      if (!s.text.empty()) {
        robot.say(s.text);
        logEvent(now, "say", s.text);
      }
      break;
    case StepAction::Look:
      ask(now, s.target);
      break;
    case StepAction::RaiseHand:
    case StepAction::MoveHand:
    case StepAction::Trajectory:  // to the figure eight's centre, where it starts
      command(robot.moveArmTo(s.hand, s.point, s.speed));
      break;
    case StepAction::Home:
      if (s.both_arms || s.hand == Arm::Left) command(robot.moveArm(Arm::Left, kBaxterNeutral, s.speed));
      if (s.both_arms || s.hand == Arm::Right) command(robot.moveArm(Arm::Right, kBaxterNeutral, s.speed));
      break;
    case StepAction::ShowFace:
      robot.showFace(drawFace(s.expression));
      logEvent(now, "face", s.expression);
      break;
    case StepAction::PlaceObjects:
      for (const auto& [object, marker] : s.placements) {
        world_.placeObject(object, marker);
        logEvent(now, "object_placement", object + " " + marker);
      }
      wait_ = KeyWait::Placement;
      wait_since_ = now;
      break;
    case StepAction::WalkTo:
      world_.walkTo(s.spot);
      logEvent(now, "instruction", "walk " + s.spot);
      wait_ = KeyWait::Arrival;
      wait_since_ = now;
      break;
    case StepAction::WaitKey:
      wait_ = KeyWait::Prompt;
      wait_since_ = now;
      break;
    case StepAction::Annotate:
      wait_ = KeyWait::Annotation;
      wait_since_ = now;
      break;
    case StepAction::WaitFixation:
    case StepAction::Pause:
    case StepAction::ReachPoints:  // planned into move_hand steps; never run itself
      break;
  }
}

bool Sequencer::armArrived(TimestampNs now) {
  const double t = toSeconds(now - phase_start_);
  if (t > options_.move_timeout_s) {
    abort(now, "step " + std::to_string(index_) + " (" + plan_.steps[static_cast<size_t>(index_)].label + "): the hand did not arrive within " +
                   std::to_string(static_cast<int>(options_.move_timeout_s)) + " s");
    return false;
  }
  return t >= 0.1 && !world_.robot().state().moving;
}

void Sequencer::endStep(TimestampNs now, const std::string& how) {
  logEvent(now, "step_end", std::to_string(index_) + " " + how);
  wait_ = KeyWait::None;
  ++index_;
  if (index_ >= static_cast<int>(plan_.steps.size())) {
    state_ = SequencerState::Finished;
    status_ = "finished";
    logEvent(now, "protocol_end", status_);
    return;
  }
  beginStep(now);
}

bool Sequencer::runStep(TimestampNs now) {
  if (state_ != SequencerState::Running) return false;
  const PlannedStep& s = plan_.steps[static_cast<size_t>(index_)];
  const double t = toSeconds(now - phase_start_);
  auto next = [&](int phase) {
    phase_ = phase;
    phase_start_ = now;
  };
  auto finish = [&](const std::string& how = "done") {
    endStep(now, how);
    return true;
  };
  auto keyWait = [&](KeyWait w) {
    if (wait_ != w) {
      wait_ = w;
      wait_since_ = now;
    }
  };
  switch (s.action) {
    case StepAction::Say:
      return !s.wait || t >= speechSeconds(s.text) ? finish() : false;
    case StepAction::Look:
    case StepAction::ShowFace:
    case StepAction::ReachPoints:
      return finish();
    case StepAction::RaiseHand:
      return !s.wait || armArrived(now) ? finish() : false;
    case StepAction::Home:
      return armArrived(now) ? finish() : false;
    case StepAction::MoveHand:
      if (phase_ == 0) {
        if (!armArrived(now)) return false;
        next(1);
      }
      if (toSeconds(now - phase_start_) < s.hold_s) return false;
      if (s.calibration) window("fixation_window", s.target, phase_start_, now, true);  // the plan names the hand
      return finish();
    case StepAction::Trajectory: {
      if (phase_ == 0) {
        if (!armArrived(now)) return false;
        next(1);
      }
      const double tt = toSeconds(now - phase_start_), total = s.period_s * s.cycles;
      if (tt >= total) {
        window("pursuit_window", s.target, phase_start_, now, s.calibration);
        return finish();
      }
      // A horizontal figure eight in the plane facing the participant: y across, z up.
      const double w = 2 * kPi * tt / s.period_s;
      const Eigen::Vector3d p = s.point + Eigen::Vector3d(0, 0.5 * s.size.x() * std::sin(w), 0.5 * s.size.y() * std::sin(2 * w));
      if (!world_.robot().moveArmTo(s.hand, p, 1.0)) {
        abort(now, "step " + std::to_string(index_) + " (" + s.label + "): the figure eight left the arm's reach");
        return false;
      }
      return false;
    }
    case StepAction::Ask:
      if (phase_ == 0) {
        if (t < speechSeconds(s.text)) return false;
        next(1);
      }
      keyWait(KeyWait::Answer);
      if (!next_pressed_) return false;
      logEvent(now, "answer", ns(phase_start_) + " " + ns(now));
      return finish();
    case StepAction::Fixate:
      if (phase_ == 0) {
        if (!s.text.empty() && t < speechSeconds(s.text)) return false;
        ask(now, s.target);
        next(1);
      }
      if (s.until_key) {
        keyWait(KeyWait::Fixation);
        if (!next_pressed_) return false;
      } else if (toSeconds(now - phase_start_) < s.hold_s) {
        return false;
      }
      window("fixation_window", s.target, phase_start_, now, s.calibration);
      return finish();
    case StepAction::PlaceObjects:
    case StepAction::WalkTo:
    case StepAction::WaitKey:
      return next_pressed_ ? finish() : false;
    case StepAction::Annotate:
      if (next_pressed_) return finish();
      return s.timeout_s > 0 && t >= s.timeout_s ? finish("timeout") : false;
    case StepAction::WaitFixation:
      if (fixation_.accepted()) {
        logEvent(now, "fixation_accepted", s.target + " " + ns(fixation_.acceptedAt()));
        return finish();
      }
      return t >= s.timeout_s ? finish("timeout") : false;
    case StepAction::Pause:
      return t >= s.hold_s ? finish() : false;
  }
  return false;
}

}  // namespace gazelab
