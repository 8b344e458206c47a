find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary for core, its sources mirroring core/ folder by folder.
add_executable(gazelab_core_tests
  core/config/lab_config_test.cc
  core/sim/participant_test.cc
  core/sim/sim_lab_test.cc
  core/camera/kinect_disparity_model_test.cc
  core/devices/baxter_kinematics_test.cc
  core/recording/session_writer_test.cc
)
target_link_libraries(gazelab_core_tests PRIVATE gazelab_core GTest::gtest GTest::gtest_main)
target_compile_definitions(gazelab_core_tests PRIVATE GAZELAB_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
gtest_discover_tests(gazelab_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(GAZELAB_BUILD_UI)
  add_subdirectory(ui)
endif()
