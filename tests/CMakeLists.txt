find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary for core, its sources mirroring core/ folder by folder.
add_executable(gazelab_core_tests
  core/config/lab_config_test.cc
  core/util/helper_thread_test.cc
  core/util/json_text_test.cc
  core/sim/participant_test.cc
  core/sim/scene_test.cc
  core/sim/renderer_test.cc
  core/sim/sim_lab_test.cc
  core/sim/group_session_test.cc
  core/sim/board_holder_test.cc
  core/camera/camera_model_test.cc
  core/camera/kinect_disparity_model_test.cc
  core/calibration/calibration_test_data.cc
  core/calibration/board_test.cc
  core/calibration/camera_calibration_test.cc
  core/calibration/calibration_file_test.cc
  core/calibration/stereo_calibration_test.cc
  core/calibration/vergence_test.cc
  core/calibration/active_head_calibration_test.cc
  core/calibration/robot_marker_test.cc
  core/calibration/zoom_lens_fit_test.cc
  core/calibration/focus_table_test.cc
  core/calibration/rgbd_calibration_test.cc
  core/calibration/rgbd_calibration_check_test.cc
  core/calibration/pose_params_test.cc
  core/calibration/capture_folder_test.cc
  core/calibration/robot_marker_poses_test.cc
  core/calibration/view_coverage_test.cc
  core/devices/baxter_kinematics_test.cc
  core/devices/speech_synth_test.cc
  core/devices/serial/dynamixel_protocol_test.cc
  core/devices/serial/visca_protocol_test.cc
  core/devices/serial/serial_port_test.cc
  core/devices/serial/dynamixel_bus_test.cc
  core/devices/serial/servo_chain_emulator_test.cc
  core/devices/serial/pty_device_test.cc
  core/devices/serial/visca_camera_emulator_test.cc
  core/devices/serial/serial_active_head_test.cc
  core/devices/video/video_capture_camera_test.cc
  core/devices/device_clock_test.cc
  core/devices/freenect/fakenect_dump_test.cc
  core/lab/lab_test.cc
  core/lab/lab_calibrations_test.cc
  core/recording/image_file_test.cc
  core/recording/session_reader_test.cc
  core/recording/session_writer_test.cc
  core/recording/tiff_image_test.cc
  core/recording/jpeg_image_test.cc
  core/tracking/skin_face_detector_test.cc
  core/tracking/face_locator_test.cc
  core/control/head_servo_test.cc
  core/control/lens_control_test.cc
  core/control/head_control_loop_test.cc
  core/control/behaviour_arbiter_test.cc
  core/tracking/participant_skin_chart_test.cc
  core/tracking/stereo_head_pose_test.cc
  core/tracking/eye_model_fit_test.cc
  core/tracking/eye_axes_test.cc
  core/tracking/iris_radius_estimate_test.cc
  core/tracking/face_features_test.cc
  core/tracking/gaze_tracker_test.cc
  core/tracking/eye_centre_test.cc
  core/tracking/face_landmarks_test.cc
  core/tracking/landmark_head_pose_test.cc
  core/tracking/landmark_gaze_tracker_test.cc
  core/attention/bias_correction_test.cc
  core/vfoa/vfoa_model_test.cc
  core/vfoa/vfoa_tracks_test.cc
  core/vfoa/conversation_context_test.cc
  core/vfoa/track_decoding_test.cc
  core/vfoa/vfoa_group_test.cc
  core/attention/gaze_events_test.cc
  core/attention/gaze_target_test.cc
  core/experiment/calibration_capture_test.cc
  core/experiment/fixation_acceptance_test.cc
  core/experiment/protocol_test.cc
  core/experiment/protocol_plan_test.cc
  core/experiment/sequencer_test.cc
  core/experiment/protocol_run_test.cc
  core/analysis/protocol_evaluation_test.cc
  core/analysis/participants_evaluation_test.cc
  core/analysis/vfoa_evaluation_test.cc
  core/analysis/head_control_record_test.cc
  core/analysis/session_tracking_test.cc
  core/analysis/gaze_evaluation_test.cc
)
target_link_libraries(gazelab_core_tests PRIVATE gazelab_core opencv_calib3d GTest::gtest GTest::gtest_main)
target_compile_definitions(gazelab_core_tests PRIVATE GAZELAB_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
  OPENCV_SAMPLES_DIR="${GAZELAB_OPENCV_SAMPLES_DIR}")
if(GAZELAB_HAVE_FREENECT)
  target_compile_definitions(gazelab_core_tests PRIVATE GAZELAB_HAVE_FREENECT=1)
endif()
gtest_discover_tests(gazelab_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(GAZELAB_BUILD_UI)
  add_subdirectory(ui)
endif()

# The command line, as an operator meets it.
add_test(NAME app.cli.RefusesABadLabFileNamingLineAndField
  COMMAND gazelab-cli check-lab ${CMAKE_CURRENT_SOURCE_DIR}/app/bad.lab)
set_tests_properties(app.cli.RefusesABadLabFileNamingLineAndField PROPERTIES
  PASS_REGULAR_EXPRESSION "bad.lab:7: \\[table\\] legs: unknown key.*bad.lab:8: \\[kinect\\] look_at: missing required field.*bad.lab:10: \\[kinect\\] noise_disparity: 'lots' is not a number")
# A backend GazeLab does not know, and a calibration file that does not load, each named by line and key.
add_test(NAME app.cli.CheckLabRefusesAnUnknownBackendAndABadCalibration
  COMMAND sh -c "mkdir -p \"$2\"; sed 's/^\\[kinect\\]$/[kinect]\\nbackend = kinect2/' \"$1\" > \"$2/unknown.lab\"; \"$0\" check-lab \"$2/unknown.lab\"; cp \"$1\" \"$2/cal.lab\"; printf '[calibrations]\\nrgbd = nowhere.yaml\\n' >> \"$2/cal.lab\"; \"$0\" check-lab \"$2/cal.lab\"; echo exit $?"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_SOURCE_DIR}/resources/labs/default.lab ${CMAKE_CURRENT_BINARY_DIR}/cli_check_lab)
set_tests_properties(app.cli.CheckLabRefusesAnUnknownBackendAndABadCalibration PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown.lab:89: \\[kinect\\] backend: 'kinect2' is not a kinect backend GazeLab knows; this build has: sim.*cal.lab:[0-9]+: calibrations.rgbd: .*nowhere.yaml: .*exit 1")
add_test(NAME app.cli.SimRecordsASession
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim --seconds 1 --seed 3 --out \"$1\" && test -s \"$1/kinect/disparity/000029.tiff\"" $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_session)
set_tests_properties(app.cli.SimRecordsASession PROPERTIES TIMEOUT 300 FIXTURES_SETUP sim_session)
# Seed 000 Fig. 9's run as an operator records and plots it: the person walks in, out to 3 m and
# back, turns and sits; the hand-overs are events; the three plots are written; the tracker
# drives the head most of the run and the skin-colour follower some of it (beyond the Kinect's
# eyes' reach). The run's centring is measured against the truth in HeadControlLoop/Fig9.
add_test(NAME app.cli.SimWalkThenPlotHead
  COMMAND sh -c "set -e; rm -rf \"$1\"; \"$0\" sim walk --seed 1 --out \"$1/session\" > /dev/null; grep -q control_handover \"$1/session/streams/events.csv\"; \"$0\" plot head \"$1/session\" --out \"$1/plots\"; test -s \"$1/plots/head_distance.png\"; test -s \"$1/plots/head_zoom.png\"; test -s \"$1/plots/head_vergence.png\"; echo all three plots written"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_walk)
set_tests_properties(app.cli.SimWalkThenPlotHead PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "570 control cycles over 1[89]\\.[0-9] s: the tracker drove ([6-9][0-9])\\.[0-9]%, the skin-colour follower ([1-3]?[0-9])\\.[0-9]%.*0 of 570 commands beyond the head's limits.*all three plots written")
# The tracking pipeline on a recorded session, as an operator runs it: the active head follows
# the face while recording (so its zoomed images give the eyes), and the evaluation against the
# truth prints the error before and after each bias correction.
add_test(NAME app.cli.SimThenEvaluateGaze
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim --seconds 8 --seed 2 --bias-deg 5,10 --out \"$1\" && \"$0\" evaluate \"$1\" --json \"$1/eval.json\" && grep -q lmeds \"$1/eval.json\" && grep -q true_bias_deg \"$1/eval.json\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_gaze_session)
set_tests_properties(app.cli.SimThenEvaluateGaze PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "240 Kinect frames.*from the eyes, [1-9][0-9]+ of them in the active head's images.*face +found \\(IoU >= 0.5 with the truth's face box\\) in (9[5-9]|100)\\.[0-9]% of 240 frames.*events +[0-9.]+% of 240 frames.*true bias +-?[0-9.]+, -?[0-9.]+ deg.*none .*mean .*median .*lmeds .*tracker +its own offset -?[0-9.]+, -?[0-9.]+ deg.*wrote")
# Issue 4's acceptance as an operator measures it: a 40-s session of a participant whose personal
# bias the seed draws at 5-10 deg, the Kinect calibrated from the simulated checkerboard's
# captures, then the evaluation, as it is and with 40% of the calibration frames given a wrong
# target: LMedS removes at least half of the uncorrected error. Participant 3 (76% measured),
# 4 (70%: the head's camera behind Baxter's arm, a lone eye in the other) and 6 (59%: its eyes
# are slits at the table, where the head pose stands in, by the head-to-gaze model).
foreach(seed 3 4 6)
  add_test(NAME app.cli.BiasCorrectionRemovesHalfTheError.participant${seed}
    COMMAND sh -c "set -e; rm -rf \"$1\"; mkdir -p \"$1\"; \"$0\" sim --seconds 40 --seed $2 --bias-deg 5,10 --out \"$1/session\" > /dev/null; \"$0\" sim capture rgbd --seed $2 --out \"$1/capture\" > /dev/null; \"$0\" calibrate rgbd --images \"$1/capture\" --board 9x6 --square 0.04 --out \"$1/rgbd.yaml\" > /dev/null; for outliers in 0 0.4; do \"$0\" evaluate \"$1/session\" --rgbd \"$1/rgbd.yaml\" --outliers $outliers 2> /dev/null > \"$1/evaluation.txt\"; cat \"$1/evaluation.txt\"; grep -Eq '^lmeds .* (5[0-9]|[6-9][0-9]|100)%' \"$1/evaluation.txt\"; done"
            $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_bias_participant${seed} ${seed})
  set_tests_properties(app.cli.BiasCorrectionRemovesHalfTheError.participant${seed} PROPERTIES TIMEOUT 900 FIXTURES_SETUP bias_participants)
endforeach()
# The same three participants evaluated together, as seed 001 Fig. 11 reports its figures: the
# mean over the participants of their errors, before and after, and its standard deviation; each
# with its own Kinect calibration. LMedS removes at least half of the mean error, also with 40%
# of the calibration frames given a wrong target, where the plain mean does not.
add_test(NAME app.cli.BiasCorrectionAcrossParticipants
  COMMAND sh -c "set -e; d=\"$1\"; rm -rf \"$2\"; mkdir -p \"$2\"; for outliers in 0 0.4; do \"$0\" evaluate \"$d\"3/session \"$d\"4/session \"$d\"6/session --rgbd \"$d\"3/rgbd.yaml,\"$d\"4/rgbd.yaml,\"$d\"6/rgbd.yaml --outliers $outliers 2> /dev/null > \"$2/across.txt\"; cat \"$2/across.txt\"; grep -Eq '^participants 3 simulated sessions' \"$2/across.txt\"; grep -Eq '^mean +lmeds +[0-9.]+ +(5[0-9]|[6-9][0-9])%  3 of 3' \"$2/across.txt\"; done"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_bias_participant ${CMAKE_CURRENT_BINARY_DIR}/cli_bias_across)
set_tests_properties(app.cli.BiasCorrectionAcrossParticipants PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED bias_participants)
# The real-image pipeline on a real photograph (dlib's landmarks), as an operator runs it: the
# face, the winking eye shut, the gaze from the open one; and its benchmark runs. Not added when
# GazeLab is built without dlib or the shared test data is not beside the checkout.
if(GAZELAB_HAVE_DLIB AND EXISTS ${CMAKE_SOURCE_DIR}/../shared/data/faces/facelm_test2.jpg)
  add_test(NAME app.cli.FaceOnARealPhotograph
    COMMAND gazelab-cli face ${CMAKE_SOURCE_DIR}/../shared/data/faces/facelm_test2.jpg)
  set_tests_properties(app.cli.FaceOnARealPhotograph PROPERTIES
    PASS_REGULAR_EXPRESSION "face +199 199 643 643 .*IoU 0\\.[5-9].*right eye +shut.*left  eye +open, pupil 6[34][0-9]\\.[0-9] 3[78][0-9]\\.[0-9].*gaze +eyes")
  add_test(NAME app.cli.BenchFaceRuns
    COMMAND gazelab-cli bench face ${CMAKE_SOURCE_DIR}/../shared/data/faces/facelm_test2.jpg --frames 3)
  set_tests_properties(app.cli.BenchFaceRuns PROPERTIES PASS_REGULAR_EXPRESSION "detecting .* ms.*following .* ms +\\(gaze from the eyes in 100%\\)")
endif()
# A protocol as an operator runs it headless: E2 on the simulated lab, then a protocol file with
# an unknown step refused before anything is written, naming its file, line and field.
add_test(NAME app.cli.RunE2OnTheSimulatedLab
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" run E2 --lab sim --participant P01 --seed 7 --out \"$1\" --no-head-cameras && grep -q fixation_window \"$1/streams/events.csv\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_run_e2)
set_tests_properties(app.cli.RunE2OnTheSimulatedLab PROPERTIES TIMEOUT 300 FIXTURES_SETUP e2_session
  PASS_REGULAR_EXPRESSION "protocol +E2 \\(Table fixation\\), participant P01, seed 7.*status +finished \\(10 of 10 steps\\)")
add_test(NAME app.cli.RunRefusesABadProtocolAndWritesNothing
  COMMAND sh -c "rm -rf \"$2\"; \"$0\" run \"$1\" --lab sim --participant P01 --out \"$2\"; test ! -e \"$2\" && echo nothing-written"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_SOURCE_DIR}/app/bad.protocol ${CMAKE_CURRENT_BINARY_DIR}/cli_run_bad)
set_tests_properties(app.cli.RunRefusesABadProtocolAndWritesNothing PROPERTIES
  PASS_REGULAR_EXPRESSION "bad.protocol:10: \\[step wave\\] action: 'dance' is not one of.*bad.protocol:16: \\[step hold\\] hold: .*nothing-written")
# A protocol run and a session of the simulated lab given together: refused, naming both.
add_test(NAME app.cli.EvaluateRefusesAProtocolRunWithASimulatedSession
  COMMAND gazelab-cli evaluate ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_session ${CMAKE_CURRENT_BINARY_DIR}/cli_run_e2)
set_tests_properties(app.cli.EvaluateRefusesAProtocolRunWithASimulatedSession PROPERTIES FIXTURES_REQUIRED "sim_session;e2_session"
  PASS_REGULAR_EXPRESSION "cli_run_e2 is a protocol run and .*cli_sim_session is not")
add_test(NAME app.cli.EvaluateRefusesASessionWithoutTruth
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && \"$0\" evaluate \"$1\"" $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_no_session)
set_tests_properties(app.cli.EvaluateRefusesASessionWithoutTruth PROPERTIES WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "cli_no_session/session.json: not a GazeLab session")

# The serial head end to end (issue 28): E1 over the emulated servo chain and VISCA cameras, the
# face follower driving them through the real driver; and the servo line unplugged for 3 s mid-run
# (the session complete, the gap an event, the head held until the operator's re-arm).
foreach(mode run fault)
  add_test(NAME app.cli.SerialHeadE1.${mode}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/serial_head_run.sh $<TARGET_FILE:gazelab-cli> $<TARGET_FILE:gazelab-head-emulator>
            ${CMAKE_SOURCE_DIR}/resources/labs/serial-head.lab ${CMAKE_CURRENT_BINARY_DIR}/cli_serial_head_${mode} ${mode})
  set_tests_properties(app.cli.SerialHeadE1.${mode} PROPERTIES TIMEOUT 700 PASS_REGULAR_EXPRESSION "serial head ${mode} ok")
endforeach()

# Bad command lines and interruptions (issue 25): an option a verb does not know is refused
# with the nearest known one; Ctrl-C and SIGTERM close the session marked aborted, saying why,
# with the signal's exit status; a refused track leaves its output file as it was.
add_test(NAME app.cli.RefusesAnUnknownOptionNamingTheNearest
  COMMAND gazelab-cli sim --secnds 2 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_typo)
set_tests_properties(app.cli.RefusesAnUnknownOptionNamingTheNearest PROPERTIES
  PASS_REGULAR_EXPRESSION "sim: unknown option --secnds; did you mean --seconds\\?")
foreach(signal INT TERM)
  if(signal STREQUAL "INT")
    set(status 130)
    set(name "SIGINT \\(Ctrl-C\\)")
  else()
    set(status 143)
    set(name "SIGTERM")
  endif()
  add_test(NAME app.cli.Sig${signal}ClosesTheSessionAborted
    COMMAND sh -c "rm -rf \"$1\"; \"$0\" sim --seconds 120 --no-head-cameras --out \"$1\" > /dev/null 2>&1 & p=$!; while [ ! -f \"$1/streams/kinect.csv\" ] || [ $(wc -l < \"$1/streams/kinect.csv\") -lt 10 ]; do sleep 0.1; done; kill -${signal} $p; wait $p; echo exit $?; cat \"$1/session.json\" \"$1/streams/events.csv\""
            $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_sig${signal})
  set_tests_properties(app.cli.Sig${signal}ClosesTheSessionAborted PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "exit ${status}.*\"status\": \"aborted\".*session_end,aborted: interrupted by ${name}")
endforeach()
add_test(NAME app.cli.ARefusedTrackLeavesItsOutputAsItWas
  COMMAND sh -c "echo good > \"$1\"; \"$0\" track /nonexistent --out \"$1\"; cat \"$1\"" $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_gaze_kept.csv)
set_tests_properties(app.cli.ARefusedTrackLeavesItsOutputAsItWas PROPERTIES PASS_REGULAR_EXPRESSION "nonexistent/session.json: not a GazeLab session.*good")

# The attention models from the command line on two people's head-pose tracks, and the benchmark
# (its figures printed, nothing timed).
add_test(NAME app.cli.VfoaOnTwoPeoplesTracks
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/vfoa_cli.sh $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_SOURCE_DIR}/app/vfoa ${CMAKE_CURRENT_BINARY_DIR}/cli_vfoa)
set_tests_properties(app.cli.VfoaOnTwoPeoplesTracks PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "FRR +overall +[89][0-9]\\.[0-9]%.*FRR +overall.*FRR +overall.*FRR +overall.*wrote.*FRR +ann.*confusion.*bad_tracks.csv:8: x: '1.6O00' is not a decimal number.*vfoa cli ok"
  FAIL_REGULAR_EXPRESSION "FAIL:")
add_test(NAME app.cli.VfoaOnASimulatedGroup
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/vfoa_group_cli.sh $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_vfoa_group)
set_tests_properties(app.cli.VfoaOnASimulatedGroup PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "group .*4 people \\(one walks past\\).*learned +from .*people together.*FRR +walker.*nearest target, head.*g3 \\+ eyes, together.*bad_truth.csv:3: person: 'p3' where the tracks' row 3 has 'p2'.*vfoa group cli ok"
  FAIL_REGULAR_EXPRESSION "FAIL:")
# Two simulated protocol runs scored by the attention models, each with the contexts learned on
# the other: the robot speaking, the protocol's asked target, and both.
add_test(NAME app.cli.EvaluateVfoaOnProtocolRunsWithTheirContexts
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" run E2 --lab sim --participant P01 --seed 7 --out \"$1/a\" --no-head-cameras > /dev/null && \"$0\" run E2 --lab sim --participant P02 --seed 8 --out \"$1/b\" --no-head-cameras > /dev/null && \"$0\" sim --seconds 20 --seed 9 --remarks-every 4,6 --no-head-cameras --out \"$1/c\" > /dev/null && \"$0\" evaluate \"$1/a\" \"$1/b\" \"$1/c\" --vfoa"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_vfoa_protocols)
set_tests_properties(app.cli.EvaluateVfoaOnProtocolRunsWithTheirContexts PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "vfoa model +context.*g1 +none.*g1 +speaking.*g1 +asked.*g1 +both.*vfoa by kind, head only.*E2 \\(2\\) +free viewing \\(1\\).*g1 +both +[0-9.]+ +[0-9.]+")
add_test(NAME app.cli.BenchVfoa COMMAND gazelab-cli bench vfoa --minutes 1)
set_tests_properties(app.cli.BenchVfoa PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "g3 +offline Viterbi: .* ms")

# Baxter over ROS 1: the generated messages' md5 sums, and the backend against the simulated
# Baxter's node on a master of the test's own (loopback, a free port), in a binary of its own.
if(GAZELAB_HAVE_ROS)
  add_executable(gazelab_ros_tests core/devices/ros/ros_baxter_test.cc)
  set_source_files_properties(core/devices/ros/ros_baxter_test.cc PROPERTIES COMPILE_OPTIONS -std=c++17)
  add_dependencies(gazelab_ros_tests baxter_core_msgs gazelab-baxter-sim)
  target_include_directories(gazelab_ros_tests PRIVATE ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(gazelab_ros_tests PRIVATE gazelab_core PkgConfig::ROSCPP GTest::gtest GTest::gtest_main)
  target_compile_definitions(gazelab_ros_tests PRIVATE GAZELAB_BAXTER_SIM="$<TARGET_FILE:gazelab-baxter-sim>")
  gtest_discover_tests(gazelab_ros_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  # E1 on resources/labs/ros-serial.lab through scripts/run-ros-serial.sh (master, robot node and
  # head emulator on loopback): whole, with the robot's node killed and restarted, and with the
  # master killed (100 s each in real time).
  foreach(mode none node master)
    add_test(NAME app.cli.RosSerialE1.${mode}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/ros_serial_run.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_ros_serial_${mode} ${mode})
    set_tests_properties(app.cli.RosSerialE1.${mode} PROPERTIES TIMEOUT 700 PASS_REGULAR_EXPRESSION "ros serial ${mode} ok")
  endforeach()
endif()

# The libfreenect Kinect backend with no hardware: a simulated session's Kinect stream written as
# a fakenect dump and replayed through Debian's fakenect (libfreenect-bin) into
# resources/labs/fakenect.lab (Kinect libfreenect, robot and head simulated): frames bit for
# bit, the dump's end a device_lost gap, track and evaluate as on the source; then E1 on that
# lab (100 s in real time). Each replay runs under `timeout` (fakenect blocks at a dump's end).
find_program(GAZELAB_FAKENECT fakenect)
if(GAZELAB_HAVE_FREENECT AND GAZELAB_FAKENECT)
  # The backend itself in a binary of its own, run under fakenect (its libfreenect first on the
  # library path); each test writes the dump it replays.
  add_executable(gazelab_freenect_tests core/devices/freenect/freenect_kinect_test.cc)
  target_link_libraries(gazelab_freenect_tests PRIVATE gazelab_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(gazelab_freenect_tests PRIVATE GAZELAB_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
  add_test(NAME FreenectKinect.GivesARealKinectsDisparityBitForBit
    COMMAND ${GAZELAB_FAKENECT} ${CMAKE_CURRENT_BINARY_DIR}/no_dump $<TARGET_FILE:gazelab_freenect_tests> --gtest_filter=FreenectKinect.GivesARealKinectsDisparityBitForBit)
  set_tests_properties(FreenectKinect.GivesARealKinectsDisparityBitForBit PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  add_test(NAME app.cli.FakenectReplayIsTheSourceBitForBit
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/fakenect_replay.sh replay $<TARGET_FILE:gazelab-cli> ${CMAKE_SOURCE_DIR}/resources/labs/fakenect.lab
            ${CMAKE_CURRENT_BINARY_DIR}/cli_fakenect)
  set_tests_properties(app.cli.FakenectReplayIsTheSourceBitForBit PROPERTIES TIMEOUT 300 FIXTURES_SETUP fakenect_dump
    PASS_REGULAR_EXPRESSION "180 frames identical to the source's.*replay ok" FAIL_REGULAR_EXPRESSION "FAIL:")
  add_test(NAME app.cli.RunE1OnAFakenectKinect
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/fakenect_replay.sh run $<TARGET_FILE:gazelab-cli> ${CMAKE_SOURCE_DIR}/resources/labs/fakenect.lab
            ${CMAKE_CURRENT_BINARY_DIR}/cli_fakenect)
  set_tests_properties(app.cli.RunE1OnAFakenectKinect PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED fakenect_dump
    PASS_REGULAR_EXPRESSION "status +finished \\(27 of 27 steps\\).*180 frames identical to the source's.*run ok" FAIL_REGULAR_EXPRESSION "FAIL:")
endif()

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

# Each calibration headless, from a capture the simulated lab records as an operator would.
add_test(NAME app.cli.SimCaptureThenCalibrateStereo
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/capture_then_calibrate_stereo.sh $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_capture_stereo)
set_tests_properties(app.cli.SimCaptureThenCalibrateStereo PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "views +12 kept.*pairs .*12 with the 9x6 board in both images.*vergence +-6\\.875 6\\.875 deg.*baseline +29[0-9]\\.[0-9]+ mm.*wrote.*keeps its vergence reference")
add_test(NAME app.cli.SimCaptureThenCalibrateRgbd
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim capture rgbd --views 16 --seed 3 --out \"$1\" && \"$0\" calibrate rgbd --images \"$1\" --board 9x6 --square 0.04 --out \"$1/rgbd.yaml\" && grep -q disparity_distortion \"$1/rgbd.yaml\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_capture_rgbd)
set_tests_properties(app.cli.SimCaptureThenCalibrateRgbd PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "16 colour \\+ disparity pairs.*IR RMS.*residual +0\\.[0-9]+ disparity units with Ddelta.*wrote")
add_test(NAME app.cli.SimCaptureThenCalibrateZoom
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim capture zoom --settings 7 --views 6 --seed 3 --out \"$1\" && \"$0\" calibrate zoom --images \"$1\" --board 9x6 --square 0.02 --out \"$1/zoom.yaml\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_capture_zoom)
set_tests_properties(app.cli.SimCaptureThenCalibrateZoom PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "focus table  for 1\\.20 m: .*zoom 1\\.000 .*leave-one-out fx error: worst 0\\.[0-9]+% of fx.*wrote")
# The operator's chain: the colour camera's intrinsics, then the robot-camera transform with them.
add_test(NAME app.cli.SimCaptureThenCalibrateRobotMarker
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim capture camera --views 12 --seed 3 --out \"$1/camera\" && \"$0\" calibrate camera --images \"$1/camera\" --board 9x6 --square 0.04 --out \"$1/kinect.yaml\" && \"$0\" sim capture robot-marker --views 16 --seed 3 --out \"$1/marker\" && \"$0\" calibrate robot-marker --images \"$1/marker\" --camera \"$1/kinect.yaml\" --out \"$1/robot.yaml\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_capture_robot)
set_tests_properties(app.cli.SimCaptureThenCalibrateRobotMarker PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "poses .*with the 3x3 marker in view.*camera<-base +rotation.*wrote")
# The stereo pair on OpenCV's real images (left01..right14.jpg in one folder).
add_test(NAME app.cli.CalibrateStereoOnOpenCvSamples
  COMMAND gazelab-cli calibrate stereo --images ${GAZELAB_OPENCV_SAMPLES_DIR} --left-pattern "left[0-9]*.jpg" --right-pattern "right[0-9]*.jpg"
          --board 9x6 --square 0.025 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_opencv_stereo.yaml)
set_tests_properties(app.cli.CalibrateStereoOnOpenCvSamples PROPERTIES
  PASS_REGULAR_EXPRESSION "1[0-9] with the 9x6 board in both images.*RMS +0\\.[0-4][0-9]+ px.*baseline +8[0-9]\\.[0-9]+ mm.*wrote")
# Disparity that is not raw 11-bit (a colour image in its place) is refused naming the file; nothing is written.
add_test(NAME app.cli.CalibrateRgbdRefusesEightBitDisparityAndWritesNothing
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sim capture rgbd --views 4 --seed 4 --out \"$1\" >/dev/null && cp \"$1/color/view_002.png\" \"$1/disparity/view_002.png\" && \"$0\" calibrate rgbd --images \"$1\" --board 9x6 --square 0.04 --out \"$1/rgbd.yaml\"; test ! -e \"$1/rgbd.yaml\" && echo no-file"
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_capture_bad_rgbd)
set_tests_properties(app.cli.CalibrateRgbdRefusesEightBitDisparityAndWritesNothing PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "disparity/view_002.png: is 8-bit; raw Kinect disparity needs 16 bits.*no-file")
# The skin chart's samples: a region beyond the image is refused, naming the file; nothing written.
add_test(NAME app.cli.SkinChartRefusesARegionOutsideTheImage
  COMMAND sh -c "rm -f \"$1\"; \"$0\" skin chart \"$2@0,0,9999,10\" --out \"$1\"; test ! -e \"$1\""
          $<TARGET_FILE:gazelab-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_skin_chart.png ${CMAKE_SOURCE_DIR}/resources/tracking/skin_chart.png)
set_tests_properties(app.cli.SkinChartRefusesARegionOutsideTheImage PROPERTIES
  PASS_REGULAR_EXPRESSION "skin_chart.png: the region 0,0,9999,10 reaches outside the image")
