#pragma once
// The workstation's main window: live camera views and device status in docks around the 3D
// view of the lab, updated from the lab runner at display rate.
#include <QMainWindow>
#include <QPointer>
#include <memory>

#include "camera/camera_model.h"
#include "geometry/pose.h"

class QPushButton;
class QTableWidget;
class QLabel;
class QTimer;

namespace gazelab {

class CalibrationWizard;
class GazeCalibrationPage;
class GazePanel;
class HeadPanel;
class ImageView;
class LiveGazeTracker;
class LabRunner;
class SceneView;
class SequencerPanel;
class VfoaTimeline;
class VfoaTracksDialog;
struct LabConfig;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(const LabConfig& lab, std::uint64_t seed, QWidget* parent = nullptr);
  ~MainWindow() override;

  ImageView* kinectView() const { return kinect_; }
  ImageView* depthView() const { return depth_; }
  ImageView* headLeftView() const { return head_left_; }
  ImageView* headRightView() const { return head_right_; }
  ImageView* robotCameraView() const { return robot_cam_; }
  SceneView* sceneView() const { return scene_; }
  VfoaTimeline* vfoaTimeline() const { return vfoa_; }
  GazePanel* gazePanel() const { return gaze_panel_; }
  SequencerPanel* sequencerPanel() const { return sequencer_; }
  HeadPanel* headPanel() const { return head_panel_; }
  // The operator's Stop (Esc, the toolbar's button): every motor halts and the head stays
  // latched until re-armed; a running protocol is stopped too.
  void stopAllMotors();
  LiveGazeTracker& gazeTracker() const { return *gaze_; }
  std::int64_t framesShown() const { return frames_shown_; }
  LabRunner& lab() const { return *runner_; }

  // The Calibrate menu's wizards, in the order an operator runs them. The robot–camera wizard
  // needs the Kinect colour camera's calibration (the last one saved by the intrinsics or
  // RGB-D wizard); without one it says so and returns nullptr.
  enum class Calibration { KinectIntrinsics, HeadLeftIntrinsics, HeadRightIntrinsics, Rgbd, RobotMarker, HeadStereo, Zoom };
  CalibrationWizard* openCalibration(Calibration which);
  // Participant ▸ Gaze calibration: the page (one at a time), fed with the live gaze.
  GazeCalibrationPage* openGazeCalibration();
  VfoaTracksDialog* openVfoaTracks();  // Experiment ▸ Attention in head-pose tracks
  // File ▸ Reload lab, and a wizard's result put into a lab file: asks for the lab to be
  // reopened from `lab_file` (labReloadRequested), unless a protocol is running, which it says.
  // False when it was not asked.
  bool reloadLab(const QString& lab_file);

 signals:
  // The window's owner reopens the lab from this file in a new window, and closes this one.
  void labReloadRequested(const QString& lab_file);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void refresh();
  QDockWidget* addImageDock(const QString& title, const QString& name, ImageView* view, Qt::DockWidgetArea area);

  std::unique_ptr<LabRunner> runner_;
  std::unique_ptr<LiveGazeTracker> gaze_;
  GazePanel* gaze_panel_ = nullptr;
  SequencerPanel* sequencer_ = nullptr;
  HeadPanel* head_panel_ = nullptr;
  QPushButton* toolbar_rearm_ = nullptr;
  QPointer<GazeCalibrationPage> gaze_calibration_;
  QPointer<VfoaTracksDialog> vfoa_tracks_;
  CameraModel color_camera_;          // the tracker's colour camera, for its overlay
  Pose color_to_lab_ = Pose::Identity();
  SceneView* scene_ = nullptr;
  VfoaTimeline* vfoa_ = nullptr;
  ImageView *kinect_, *depth_, *head_left_, *head_right_, *robot_cam_;
  QTableWidget* status_ = nullptr;
  QPushButton* rearm_head_ = nullptr;
  std::string shown_rearm_answer_;
  QLabel* clock_label_ = nullptr;
  QTimer* timer_ = nullptr;
  std::int64_t last_frame_ = -1, frames_shown_ = 0;
};

}  // namespace gazelab
