find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary for core, its sources mirroring core/ folder by folder.
add_executable(gazelab_core_tests
  core/config/lab_config_test.cc
  core/sim/participant_test.cc
  core/sim/scene_test.cc
  core/sim/sim_lab_test.cc
  core/sim/board_holder_test.cc
  core/sim/calibration_capture_test.cc
  core/camera/kinect_disparity_model_test.cc
  core/calibration/calibration_test_data.cc
  core/calibration/board_test.cc
  core/calibration/camera_calibration_test.cc
  core/calibration/calibration_file_test.cc
  core/calibration/stereo_calibration_test.cc
  core/calibration/vergence_test.cc
  core/calibration/robot_marker_test.cc
  core/calibration/zoom_lens_fit_test.cc
  core/calibration/rgbd_calibration_test.cc
  core/calibration/pose_params_test.cc
  core/calibration/capture_folder_test.cc
  core/calibration/robot_marker_poses_test.cc
  core/calibration/view_coverage_test.cc
  core/devices/baxter_kinematics_test.cc
  core/recording/session_writer_test.cc
)
target_link_libraries(gazelab_core_tests PRIVATE gazelab_core opencv_calib3d GTest::gtest GTest::gtest_main)
target_compile_definitions(gazelab_core_tests PRIVATE GAZELAB_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
  OPENCV_SAMPLES_DIR="${GAZELAB_OPENCV_SAMPLES_DIR}")
gtest_discover_tests(gazelab_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(GAZELAB_BUILD_UI)
  add_subdirectory(ui)
endif()

# The command line, as an operator meets it.
add_test(NAME app.cli.RefusesABadLabFileNamingLineAndField
  COMMAND gazelab-cli check-lab ${CMAKE_CURRENT_SOURCE_DIR}/app/bad.lab)
set_tests_properties(app.cli.RefusesABadLabFileNamingLineAndField PROPERTIES
  PASS_REGULAR_EXPRESSION "bad.lab:7: \\[table\\] legs: unknown key.*bad.lab:8: \\[kinect\\] look_at: missing required field.*bad.lab:10: \\[kinect\\] noise_disparity: 'lots' is not a number")
add_test(NAME app.cli.SimRecordsASession
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim --seconds 1 --seed 3 --out \"$1\" && test -s \"$1/kinect/disparity/000029.png\"" $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_session)
set_tests_properties(app.cli.SimRecordsASession PROPERTIES TIMEOUT 300)

# Camera calibration from a folder, on OpenCV's real sample images (opencv-doc), with the
# refinement window of OpenCV's own sample: the published calibration within 1 px.
add_test(NAME app.cli.CalibrateCameraOnOpenCvSamples
  COMMAND sh -c "rm -f \"$1\" && \"$0\" calibrate camera --images \"$2\" --pattern 'left[0-9]*.jpg' --board 9x6 --square 0.025 --fix-aspect --subpix-window 11 --out \"$1\" && grep -q camera_matrix \"$1\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_left.yaml ${GAZELAB_OPENCV_SAMPLES_DIR})
set_tests_properties(app.cli.CalibrateCameraOnOpenCvSamples PROPERTIES
  PASS_REGULAR_EXPRESSION "13 with the 9x6 board.*RMS +0\\.408.*fx, fy +53[56]\\.[0-9]+ .*cx, cy +342\\.[0-9]+ .*, 235\\.[0-9]+ .*wrote")
add_test(NAME app.cli.CalibrateRefusesTooFewViewsAndWritesNothing
  COMMAND sh -c "rm -f \"$1\"; \"$0\" calibrate camera --images \"$2\" --pattern 'left0[12].jpg' --out \"$1\"; test ! -e \"$1\" && echo no-file"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_two.yaml ${GAZELAB_OPENCV_SAMPLES_DIR})
set_tests_properties(app.cli.CalibrateRefusesTooFewViewsAndWritesNothing PROPERTIES
  PASS_REGULAR_EXPRESSION "at least 3 views.*nothing was written.*no-file")
