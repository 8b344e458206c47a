#include "calibration/board.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration_test_data.h"
#include "config/key_value_file.h"
#include "recording/image_file.h"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gazelab_board_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Board, ParsesSizesAndRefusesBadOnes) {
  const BoardSpec b = BoardSpec::parse("9x6", 0.025);
  EXPECT_EQ(b.cols, 9);
  EXPECT_EQ(b.rows, 6);
  const auto pts = b.objectPoints();
  ASSERT_EQ(pts.size(), 54u);
  EXPECT_FLOAT_EQ(pts[10].x, 0.025f);  // row 1, column 1
  EXPECT_FLOAT_EQ(pts[10].y, 0.025f);
  EXPECT_THROW(BoardSpec::parse("9by6", 0.025), std::invalid_argument);
  EXPECT_THROW(BoardSpec::parse("9x6x2", 0.025), std::invalid_argument);
  EXPECT_THROW(BoardSpec::parse("1x6", 0.025), std::invalid_argument);
  EXPECT_THROW(BoardSpec::parse("7x7", 0.025), std::invalid_argument);
  EXPECT_THROW(BoardSpec::parse("9x6", 0.0), std::invalid_argument);
}

// On OpenCV's real images: every one of the 13 shows the 9x6 board; asked for a 7x5 board,
// none does, and each image is named with the reason.
TEST(Board, FindsTheRealSampleBoardsAndNamesImagesWithoutOne) {
  const std::string dir = testing::openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample images are missing (Debian package opencv-doc)";
  const FolderViews right = loadBoardViews(dir, BoardSpec::parse("9x6", 0.025), "left[0-9][0-9].jpg");
  EXPECT_EQ(right.views.size(), 13u);
  EXPECT_TRUE(right.rejected.empty());
  EXPECT_EQ(right.image_size, cv::Size(640, 480));
  const FolderViews wrong = loadBoardViews(dir, BoardSpec::parse("7x5", 0.025), "left0[1-3].jpg");
  EXPECT_TRUE(wrong.views.empty());
  ASSERT_EQ(wrong.rejected.size(), 3u);
  EXPECT_NE(wrong.rejected[0].find("left01.jpg: no 7x5 board found"), std::string::npos) << wrong.rejected[0];
}

TEST(Board, RefusesTruncatedUnreadableAndMixedImages) {
  const std::string dir = testing::openCvSampleFolder();
  if (dir.empty()) GTEST_SKIP() << "OpenCV's sample images are missing (Debian package opencv-doc)";
  const fs::path work = freshFolder("bad");
  // A JPEG cut in half, a PNG cut short, and a text file named like an image.
  std::ifstream in(dir + "/left01.jpg", std::ios::binary);
  const std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(work / "cut.jpg", std::ios::binary) << jpeg.substr(0, jpeg.size() / 2);
  cv::Mat image = cv::imread(dir + "/left01.jpg");
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  std::ofstream(work / "cut.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size() - 30));
  std::ofstream(work / "notes.jpg") << "not an image";
  for (const char* name : {"cut.jpg", "cut.png", "notes.jpg"}) {
    try {
      readImageFile((work / name).string(), cv::IMREAD_GRAYSCALE);
      ADD_FAILURE() << name << " was read";
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  cv::imwrite((work / "good.png").string(), image);
  const FolderViews views = loadBoardViews(work.string(), BoardSpec());
  EXPECT_EQ(views.views.size(), 1u);
  ASSERT_EQ(views.rejected.size(), 3u);
  EXPECT_NE(views.rejected[0].find("truncated JPEG"), std::string::npos) << views.rejected[0];
  EXPECT_NE(views.rejected[1].find("truncated PNG"), std::string::npos) << views.rejected[1];

  // One image at another resolution than the others: the folder is refused, naming it.
  cv::imwrite((work / "good2.png").string(), image);
  cv::Mat half;
  cv::resize(image, half, {320, 240});
  cv::imwrite((work / "small.png").string(), half);
  try {
    loadBoardViews(work.string(), BoardSpec());
    ADD_FAILURE() << "mixed sizes were accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("small.png: is 320x240, the other images 640x480"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadBoardViews((work / "missing").string(), BoardSpec()), FileError);
  EXPECT_THROW(loadBoardViews(work.string(), BoardSpec(), "*.tiff"), FileError);
}

}  // namespace
}  // namespace gazelab
