set(CMAKE_AUTOMOC ON)
add_executable(gazelab_ui_main_window_test main_window_test.cc)
target_link_libraries(gazelab_ui_main_window_test PRIVATE gazelab_ui Qt6::Test)
add_test(NAME ui.MainWindow COMMAND gazelab_ui_main_window_test)
set_tests_properties(ui.MainWindow PROPERTIES TIMEOUT 300)

add_executable(gazelab_ui_language_test i18n/language_test.cc)
target_link_libraries(gazelab_ui_language_test PRIVATE gazelab_ui Qt6::Test)
target_compile_definitions(gazelab_ui_language_test PRIVATE GAZELAB_TRANSLATIONS_DIR="${CMAKE_SOURCE_DIR}/translations")
add_test(NAME ui.Language COMMAND gazelab_ui_language_test)
set_tests_properties(ui.Language PROPERTIES TIMEOUT 120)

# The calibration wizards, one ctest per wizard chain. They drive the live simulated lab, which
# renders in real time on a core of its own; beside the suite's CPU-bound tests on two cores it
# falls far behind, so each runs alone.
add_executable(gazelab_ui_calibration_wizard_test calibration/calibration_wizard_test.cc)
target_link_libraries(gazelab_ui_calibration_wizard_test PRIVATE gazelab_ui Qt6::Test)
foreach(fn intrinsicsThenRobotMarker rgbdCancelThenSolve zoomStepsTheLens stereoPairFromTheHead)
  add_test(NAME ui.CalibrationWizard.${fn} COMMAND gazelab_ui_calibration_wizard_test ${fn})
  set_tests_properties(ui.CalibrationWizard.${fn} PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=840000)
endforeach()

# The participant's gaze calibration page on the live simulated lab (30 s of lab time).
add_executable(gazelab_ui_gaze_calibration_page_test tracking/gaze_calibration_page_test.cc)
target_link_libraries(gazelab_ui_gaze_calibration_page_test PRIVATE gazelab_ui Qt6::Test)
add_test(NAME ui.GazeCalibrationPage COMMAND gazelab_ui_gaze_calibration_page_test)
set_tests_properties(ui.GazeCalibrationPage PROPERTIES TIMEOUT 600 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=590000)

# The experiment sequencer panel: protocols run through it on the live simulated lab, the
# operator's keys pressed as a person would. E2 runs in real time; the rest as fast as the lab.
add_executable(gazelab_ui_sequencer_panel_test experiment/sequencer_panel_test.cc)
target_link_libraries(gazelab_ui_sequencer_panel_test PRIVATE gazelab_ui Qt6::Test)
target_compile_definitions(gazelab_ui_sequencer_panel_test PRIVATE GAZELAB_TESTS_DIR="${CMAKE_SOURCE_DIR}/tests")
foreach(fn runsE2PressingKeysAsAnOperator escapeStopsAndKeepsTheSession refusesABadProtocolOrAName eachProtocolRunsInTheGui)
  add_test(NAME ui.SequencerPanel.${fn} COMMAND gazelab_ui_sequencer_panel_test ${fn})
  set_tests_properties(ui.SequencerPanel.${fn} PROPERTIES TIMEOUT 900 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=880000)
endforeach()

# The same panel running E1 on resources/labs/ros-serial.lab: Baxter over a ROS master of the
# test's own with the simulated Baxter's node, the head over its emulated serial lines
# (scripts/run-ros-serial.sh starts and stops them around the test).
if(GAZELAB_HAVE_ROS)
  add_test(NAME ui.SequencerPanel.runsE1OnRosAndSerialDevices
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/run-ros-serial.sh --build ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/ui_ros_serial
            --port free --lines ${CMAKE_CURRENT_BINARY_DIR}/ui_ros_serial_lines --exec $<TARGET_FILE:gazelab_ui_sequencer_panel_test> runsE1OnRosAndSerialDevices)
  set_tests_properties(ui.SequencerPanel.runsE1OnRosAndSerialDevices PROPERTIES TIMEOUT 900 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=880000
    PASS_REGULAR_EXPRESSION "E1 through the panel over ROS and serial lines.*Totals: [0-9]+ passed, 0 failed, 0 skipped")
endif()

# Experiment ▸ Attention in head-pose tracks on a simulated group's files.
add_executable(gazelab_ui_vfoa_tracks_dialog_test tracking/vfoa_tracks_dialog_test.cc)
target_link_libraries(gazelab_ui_vfoa_tracks_dialog_test PRIVATE gazelab_ui Qt6::Test)
add_test(NAME ui.VfoaTracksDialog COMMAND gazelab_ui_vfoa_tracks_dialog_test)
set_tests_properties(ui.VfoaTracksDialog PROPERTIES TIMEOUT 300)

# The active head's dock on the live simulated lab: who drives the head, the jog, Esc and Re-arm.
add_executable(gazelab_ui_head_panel_test lab/head_panel_test.cc)
target_link_libraries(gazelab_ui_head_panel_test PRIVATE gazelab_ui Qt6::Test)
add_test(NAME ui.HeadPanel COMMAND gazelab_ui_head_panel_test)
set_tests_properties(ui.HeadPanel PROPERTIES TIMEOUT 300)
