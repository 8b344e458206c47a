cmake_minimum_required(VERSION 3.25)
project(GazeLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # -O3: the renderer's loops vectorise
endif()

option(GAZELAB_BUILD_TESTS "Build the GoogleTest and QtTest suites" ON)
option(GAZELAB_BUILD_UI "Build the Qt 6 workstation (gazelab) and its UI library" ON)
option(GAZELAB_WITH_ROS "Build the Baxter ROS 1 backend when roscpp is found" ON)
option(GAZELAB_WITH_FREENECT "Build the libfreenect Kinect backend when libfreenect is found" ON)
option(GAZELAB_WITH_DLIB "Build face landmarks for real images (dlib) when dlib is found" ON)
# libFuzzer targets for every reader (tests/fuzz): needs clang; scripts/fuzz.sh builds them in
# build-fuzz/ with the UI and the test suites off.
option(GAZELAB_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(GAZELAB_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAZELAB_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Required: every part of the core and the simulated lab.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(Ceres 2.1 REQUIRED)
find_package(TIFF 4 REQUIRED)  # the Kinect's disparity in sessions (recording/tiff_image.h)
find_package(JPEG REQUIRED)    # its colour (recording/jpeg_image.h)
# OpenCV's real sample images (Debian's opencv-doc), for the calibration tests and benchmark.
set(GAZELAB_OPENCV_SAMPLES_DIR "/usr/share/doc/opencv-doc/examples/data" CACHE PATH "OpenCV sample data (left01.jpg ...)")
find_package(PkgConfig REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # the disparity's strips (recording/tiff_image.h)
find_package(Threads REQUIRED)

# Optional device backends: detected, never required.
set(GAZELAB_HAVE_FREENECT OFF)
if(GAZELAB_WITH_FREENECT)
  pkg_check_modules(FREENECT QUIET IMPORTED_TARGET libfreenect)
  if(FREENECT_FOUND)
    set(GAZELAB_HAVE_FREENECT ON)
  endif()
endif()
set(GAZELAB_HAVE_ROS OFF)
if(GAZELAB_WITH_ROS)
  # roscpp and the message packages from Debian; Baxter's own messages are generated from
  # resources/ros by Debian's gencpp (it needs /usr/bin/python3, whose genmsg it imports).
  pkg_check_modules(ROSCPP QUIET IMPORTED_TARGET roscpp sensor_msgs std_msgs geometry_msgs)
  find_file(GAZELAB_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
  find_program(GAZELAB_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(ROSCPP_FOUND AND GAZELAB_GENCPP AND GAZELAB_ROS_PYTHON AND EXISTS /usr/share/std_msgs/msg AND EXISTS /usr/share/geometry_msgs/msg)
    set(GAZELAB_HAVE_ROS ON)
  endif()
endif()
# dlib's face detector and 68 landmarks (Debian's libdlib-dev; the model is libdlib-data's).
set(GAZELAB_HAVE_DLIB OFF)
if(GAZELAB_WITH_DLIB)
  find_package(dlib CONFIG QUIET)
  if(dlib_FOUND)
    set(GAZELAB_HAVE_DLIB ON)
  endif()
endif()
message(STATUS "GazeLab backends: simulated lab ON, libfreenect ${GAZELAB_HAVE_FREENECT}, ROS 1 ${GAZELAB_HAVE_ROS}, dlib face landmarks ${GAZELAB_HAVE_DLIB}")

set(GAZELAB_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
set(GAZELAB_EXPERIMENTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/experiments")

if(GAZELAB_BUILD_TESTS)
  enable_testing()
endif()

if(GAZELAB_BUILD_UI)
  # Found here so that Qt's imported targets are visible to ui/, app/ and tests/ alike.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts LinguistTools Test)
endif()

add_subdirectory(core)
if(GAZELAB_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(GAZELAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GAZELAB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
