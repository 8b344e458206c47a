#pragma once
// What the real-image tests share: the real frontal photograph (../shared/data, README there)
// and one dlib detector for the whole test binary (loading the 100 MB model takes a second).
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "tracking/face_landmarks.h"

namespace gazelab {

inline const std::string kRealFacePhoto = std::string(GAZELAB_SHARED_DATA_DIR) + "/faces/facelm_test2.jpg";

// Null when GazeLab was built without dlib or its model is not installed.
inline const FaceLandmarkDetector* sharedLandmarkDetector() {
  static const std::unique_ptr<FaceLandmarkDetector> d = [] {
    return FaceLandmarkDetector::available() && std::filesystem::exists(FaceLandmarkDetector::defaultModelFile())
               ? std::make_unique<FaceLandmarkDetector>()
               : nullptr;
  }();
  return d.get();
}

}  // namespace gazelab

// Skips the test, saying why, without dlib, its model or the photograph.
#define REQUIRE_DLIB_AND_PHOTO()                                                                                                            \
  if (!::gazelab::sharedLandmarkDetector())                                                                                                 \
    GTEST_SKIP() << "built without dlib or without " << ::gazelab::FaceLandmarkDetector::defaultModelFile() << ": not run";                 \
  if (!std::filesystem::exists(::gazelab::kRealFacePhoto)) GTEST_SKIP() << ::gazelab::kRealFacePhoto << " is missing: not run"
