#pragma once
// What a calibration wizard needs to know about its calibration: which cameras it shows and
// captures, the board, what the simulated lab's assistant should do, how to drive the devices
// when the capture is automatic, and the solve (run off the UI thread) with its saved result.
// One spec per calibration (wizard_specs.h); the wizard itself (calibration_wizard.h) is shared.
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calibration/board.h"
#include "geometry/pose.h"
#include "lab/lab_runner.h"

namespace gazelab {

enum class WizardChannel { KinectColor, KinectIr, HeadLeft, HeadRight };

// One capture: each channel's image and the board's corners in it (empty where the board was
// not found; only a spec's optional channels may lack it), with the device readings of the moment.
struct WizardView {
  QString name;
  std::vector<cv::Mat> images;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::Mat disparity;
  Pose base_from_hand = Pose::Identity();
  double zoom = 0, focus = 0;
  double vergence[2] = {0, 0};  // the head's vergence joints (left, right; rad) when it was taken
  bool held_out = false;   // kept out of the fit, for the held-out check
};

struct WizardSolution {
  QString summary;                 // the result page's text
  std::vector<double> errors;      // per fitted view (in order), px
  double held_out_rms = -1;        // px over the held-out views; -1 when there were none
  QString held_out;                // the held-out check in words, when it is not a pixel RMS
  std::function<void(const std::string& path)> save;  // throws FileError
};

// fraction in 0..1, or -1 while the solver cannot tell; returns false to stop the solve.
using SolveProgress = std::function<bool(double fraction, const QString& what)>;

// The board as the live detector found it in one frame.
struct BoardDetection {
  LabSnapshot snapshot;                                          // the frame it was found in
  std::vector<std::optional<std::vector<cv::Point2f>>> corners;  // per channel
  bool still = false;                                            // within a pixel of the previous detection
};

// An automatic capture: the wizard calls step() at every display tick.
class WizardDriver {
 public:
  enum class Step { Wait, Capture, Done };
  virtual ~WizardDriver() = default;
  virtual void start(LabRunner& lab) = 0;
  // Commands the devices; Capture when `fresh` (the detection new since the last tick, if
  // any) should become a view.
  virtual Step step(LabRunner& lab, const LabSnapshot& s, const BoardDetection* fresh) = 0;
  // Where the board should be (for a fast search), if the driver knows.
  virtual std::optional<cv::Rect> searchRegion() const { return std::nullopt; }
  // Fills the view's device readings (hand pose, lens setting).
  virtual void annotate(WizardView& view, const LabSnapshot& s) const = 0;
  // The capture did not find the board where expected: move on.
  virtual void missed() {}
  virtual QString status() const = 0;
  virtual void stop(LabRunner& lab) = 0;  // stops every motion it started
};

struct WizardSpec {
  QString title;
  QString instructions;
  std::vector<WizardChannel> channels;  // the first must show the board; those after it too, unless optional
  std::vector<bool> optional_channel;   // per channel: may lack the board
  BoardSpec board;
  int min_views = 10;
  int hold_out_every = 5;               // every Nth capture is kept out of the fit (0: none)
  bool show_coverage = true;
  std::optional<AssistantRequest> assistant;
  bool ir = false;
  std::string default_file;             // file name the result is saved under
  std::string lab_key;                  // its key in a lab file's [calibrations] (rgbd, ...); empty: not one
  std::function<std::unique_ptr<WizardDriver>()> driver;  // empty: the operator captures with the space bar
  std::function<WizardSolution(const std::vector<WizardView>& fit, const std::vector<WizardView>& held_out, const SolveProgress& progress)> solve;
};

cv::Mat channelImage(const LabSnapshot& s, WizardChannel c);
QString channelName(WizardChannel c);

}  // namespace gazelab
