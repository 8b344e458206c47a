#include "calibration/active_head_calibration.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "calibration/calibration_file.h"
#include "calibration/capture_folder.h"
#include "calibration/stereo_calibration.h"
#include "lab/lab_calibrations.h"
#include "experiment/calibration_capture.h"
#include "sim/sim_lab.h"
#include "sim/sim_lab_internal.h"
#include "../mutations.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

double angleDeg(const Pose& a, const Pose& b) { return rad2deg(Eigen::AngleAxisd((a * b.inverse()).linear()).angle()); }

// The head's pair calibrated at one vergence (a simulated capture, calibrated as `calibrate
// stereo` does), then turned to other vergence angles: Eq. 3-5 carry the calibration's
// extrinsics there, against the head's nominal kinematics, which know neither the cameras'
// offsets from their joints (5-20 mm here) nor their tilts (up to 0.6 degree). Eq. 3-5 turn each
// camera about its own axis, not its joint's, which costs what those offsets and tilts turned by
// the angle from the reference give (up to 0.13 degree and 3 mm at 0.2 rad here). The
// simulator's camera poses are the truth.
TEST(ActiveHeadCalibration, TheStereoPairFollowsTheVergenceJoints) {
  const fs::path dir = fs::temp_directory_path() / "gazelab_active_head_calibration";
  fs::remove_all(dir);
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimCaptureOptions o;
  o.kind = CaptureKind::Stereo;
  o.out_dir = (dir / "capture").string();
  o.views = 16;
  o.seed = 6;
  const SimCaptureSummary summary = captureSimulated(lab, o);
  ASSERT_TRUE(summary.vergence);
  const BoardSpec board = BoardSpec::parse("9x6", 0.04);
  const StereoFolderViews p = loadStereoViews(o.out_dir + "/left", "*", o.out_dir + "/right", "*", board);
  StereoCalibration st = calibrateStereo(p.left, p.right, calibrateCamera(p.left, p.image_size).camera, calibrateCamera(p.right, p.image_size).camera);
  st.vergence_reference = summary.vergence;
  // Through the file and a lab that names it, as the run time reads it.
  saveStereoCalibration((dir / "stereo.yaml").string(), st, {});
  std::ofstream(dir / "lab.lab") << testing::fileText(defaultLabFilePath()) << "\n[calibrations]\nstereo = stereo.yaml\n";
  const LabConfig with_stereo = LabConfig::load((dir / "lab.lab").string());
  const ActiveHeadCalibration calibrated = loadLabCalibrations(with_stereo).activeHead(with_stereo.active_head);
  ASSERT_TRUE(calibrated.pair);
  const ActiveHeadCalibration nominal = ActiveHeadCalibration::nominal(lab.active_head);

  SimLab sim(lab, o.seed);  // the capture's head
  double worst_deg = 0, worst_mm = 0, nominal_deg = 0, nominal_mm = 0;
  for (const std::array<double, 4>& q : {std::array<double, 4>{0.1, 0.05, -0.12, 0.12}, {0, 0, -0.05, 0.05}, {-0.2, 0.1, -0.25, 0.2}, {0.3, -0.1, 0.02, 0.3}}) {
    sim.headSim().q = q;
    const Pose truth = sim.activeHeadCameraPose(1).inverse() * sim.activeHeadCameraPose(0);
    auto pairOf = [&](const ActiveHeadCalibration& c) { return c.cameraPose(lab.active_head, q, 1).inverse() * c.cameraPose(lab.active_head, q, 0); };
    const Pose a = pairOf(calibrated), b = pairOf(nominal);
    const double deg = angleDeg(a, truth), mm = 1e3 * (a.translation() - truth.translation()).norm();
    const double ndeg = angleDeg(b, truth), nmm = 1e3 * (b.translation() - truth.translation()).norm();
    std::printf("vergence %+.2f %+.2f rad: calibrated %.4f deg %.2f mm, nominal %.4f deg %.2f mm from the truth\n", q[2], q[3], deg, mm, ndeg, nmm);
    worst_deg = std::max(worst_deg, deg);
    worst_mm = std::max(worst_mm, mm);
    nominal_deg = std::max(nominal_deg, ndeg);
    nominal_mm = std::max(nominal_mm, nmm);
  }
  EXPECT_LT(worst_deg, 0.2);
  EXPECT_LT(worst_mm, 4.0);
  EXPECT_LT(worst_deg, 0.25 * nominal_deg);
  EXPECT_LT(worst_mm, nominal_mm);
  // The left camera stays where the kinematics put it: the pair is what the calibration adds.
  EXPECT_TRUE(calibrated.cameraPose(lab.active_head, {0.1, 0, -0.1, 0.1}, 0).isApprox(nominal.cameraPose(lab.active_head, {0.1, 0, -0.1, 0.1}, 0)));

  // A stereo file that does not say at which vergence it was taken cannot be moved: refused.
  st.vergence_reference.reset();
  saveStereoCalibration((dir / "stereo.yaml").string(), st, {});
  const std::vector<FileIssue> problems = labCalibrationProblems(with_stereo);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "calibrations.stereo");
  EXPECT_NE(problems[0].message.find("vergence_reference_rad"), std::string::npos) << problems[0].message;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
