# gazelab_core: everything that computes or drives hardware. No Qt: testable headless.
add_library(gazelab_core STATIC
  util/clock.cc
  util/random.cc
  util/helper_thread.cc
  util/json_text.cc
  util/atomic_file.cc
  util/text_file.cc
  geometry/pose.cc
  camera/camera_model.cc
  camera/kinect_disparity_model.cc
  calibration/board.cc
  calibration/camera_calibration.cc
  calibration/calibration_file.cc
  calibration/pose_params.cc
  calibration/stereo_calibration.cc
  calibration/vergence.cc
  calibration/active_head_calibration.cc
  calibration/robot_marker.cc
  calibration/zoom_lens_fit.cc
  calibration/focus_table.cc
  calibration/rgbd_calibration.cc
  calibration/rgbd_calibration_check.cc
  calibration/capture_folder.cc
  calibration/robot_marker_poses.cc
  calibration/view_coverage.cc
  config/key_value_file.cc
  config/lab_config.cc
  devices/baxter_kinematics.cc
  devices/active_head_kinematics.cc
  devices/speech_synth.cc
  devices/device_clock.cc
  devices/backends.cc
  devices/serial/dynamixel_protocol.cc
  devices/serial/visca_protocol.cc
  devices/serial/serial_port.cc
  devices/serial/dynamixel_bus.cc
  devices/serial/servo_chain_emulator.cc
  devices/serial/pty_device.cc
  devices/serial/visca_camera_emulator.cc
  devices/serial/serial_active_head.cc
  devices/video/video_capture_camera.cc
  devices/freenect/fakenect_dump.cc
  devices/sim/sim_devices.cc
  sim/participant.cc
  sim/scene.cc
  sim/renderer.cc
  sim/sim_lab.cc
  sim/board_holder.cc
  sim/sim_truth_recorder.cc
  sim/group_session.cc
  lab/lab.cc
  lab/lab_calibrations.cc
  lab/lab_targets.cc
  lab/gaze_event.cc
  recording/session_writer.cc
  recording/session_reader.cc
  recording/image_file.cc
  recording/session_recorder.cc
  recording/tiff_image.cc
  recording/jpeg_image.cc
  experiment/calibration_capture.cc
  experiment/fixation_acceptance.cc
  experiment/participant_record.cc
  experiment/protocol.cc
  experiment/protocol_plan.cc
  experiment/sequencer.cc
  experiment/protocol_run.cc
  tracking/chroma_chart.cc
  tracking/skin_face_detector.cc
  tracking/participant_skin_chart.cc
  tracking/stereo_head_pose.cc
  tracking/face_features.cc
  tracking/registered_depth.cc
  tracking/gaze_sample.cc
  tracking/gaze_tracker.cc
  tracking/eye_model_fit.cc
  tracking/gaze_overlay.cc
  tracking/face_locator.cc
  tracking/eye_centre.cc
  tracking/face_landmarks.cc
  tracking/landmark_head_pose.cc
  tracking/landmark_gaze_tracker.cc
  tracking/eye_axes.cc
  tracking/iris_radius_estimate.cc
  control/head_face_follower.cc
  control/face_follow_loop.cc
  vfoa/view_angles.cc
  vfoa/hmm.cc
  vfoa/head_reference.cc
  vfoa/vfoa_model.cc
  vfoa/conversation_context.cc
  vfoa/track_decoding.cc
  vfoa/vfoa_group.cc
  vfoa/vfoa_tracks.cc
  vfoa/gaze_observation.cc
  attention/bias_correction.cc
  attention/gaze_events.cc
  attention/gaze_target.cc
  analysis/session_tracking.cc
  analysis/gaze_evaluation.cc
  analysis/vfoa_evaluation.cc
  analysis/protocol_evaluation.cc
  analysis/participants_evaluation.cc
)
target_include_directories(gazelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gazelab_core PUBLIC GAZELAB_RESOURCE_DIR="${GAZELAB_RESOURCE_DIR}" GAZELAB_EXPERIMENTS_DIR="${GAZELAB_EXPERIMENTS_DIR}")
# -Wno-restrict: GCC 12 at -O3 warns falsely inside std::string (GCC bug 105329).
target_compile_options(gazelab_core PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
target_link_libraries(gazelab_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads
  PRIVATE opencv_calib3d opencv_videoio Ceres::ceres PkgConfig::KDL PkgConfig::URDFDOM TIFF::TIFF JPEG::JPEG PkgConfig::ZSTD)
set_target_properties(gazelab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(GAZELAB_HAVE_DLIB)
  # dlib's headers are heavy: only the one file that wraps it sees them.
  set_source_files_properties(tracking/face_landmarks.cc PROPERTIES COMPILE_DEFINITIONS GAZELAB_HAVE_DLIB=1)
  target_link_libraries(gazelab_core PRIVATE dlib::dlib)
endif()
if(GAZELAB_HAVE_FREENECT)
  # libfreenect's Kinect backend: only the files that name it see the define.
  target_sources(gazelab_core PRIVATE devices/freenect/freenect_kinect.cc)
  set_source_files_properties(devices/backends.cc lab/lab.cc PROPERTIES COMPILE_DEFINITIONS GAZELAB_HAVE_FREENECT=1)
  target_link_libraries(gazelab_core PRIVATE PkgConfig::FREENECT)
endif()
