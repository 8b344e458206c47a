# gazelab-cli: one file per group of verbs under cli/.
add_executable(gazelab-cli gazelab_cli.cc cli/cli_args.cc cli/progress_line.cc cli/interrupt.cc cli/sim_verbs.cc cli/calibrate_verb.cc cli/tracking_verbs.cc cli/evaluate_verb.cc cli/bench_verb.cc cli/experiment_verbs.cc cli/vfoa_verb.cc cli/plot_verb.cc)
target_include_directories(gazelab-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelab-cli PRIVATE gazelab_core opencv_calib3d)
target_compile_definitions(gazelab-cli PRIVATE GAZELAB_OPENCV_SAMPLES_DIR="${GAZELAB_OPENCV_SAMPLES_DIR}")

if(GAZELAB_BUILD_UI)
  add_executable(gazelab gazelab_main.cc)
  target_link_libraries(gazelab PRIVATE gazelab_ui)
endif()

# The serial head's devices emulated on pseudo-terminals (docs/serial-head.md).
add_executable(gazelab-head-emulator gazelab_head_emulator.cc)
target_include_directories(gazelab-head-emulator PRIVATE ${CMAKE_SOURCE_DIR}/core)
target_link_libraries(gazelab-head-emulator PRIVATE gazelab_core)

# The simulated lab's Baxter as a ROS 1 node (docs/ros-baxter.md), when ROS is there.
if(GAZELAB_HAVE_ROS)
  add_executable(gazelab-baxter-sim gazelab_baxter_sim.cc)
  set_source_files_properties(gazelab_baxter_sim.cc PROPERTIES COMPILE_OPTIONS -std=c++17)
  add_dependencies(gazelab-baxter-sim baxter_core_msgs)
  target_include_directories(gazelab-baxter-sim PRIVATE ${CMAKE_SOURCE_DIR}/core ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(gazelab-baxter-sim PRIVATE gazelab_core PkgConfig::ROSCPP)
endif()
