#include "gaitkit/camera/board.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/temp_dir.h"
#include "gaitkit/camera/board_target.h"
#include "gaitkit/camera/charuco_board.h"
#include "gaitkit/util/error.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  return gaitkit::testing::TempDir("board_" + name);
}

std::string ErrorOf(const std::string& spec) {
  try {
    ParseBoard(spec);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(BoardTest, InlineSpecsParse) {
  const Board checker = ParseBoard("checkerboard:9x6:25");
  EXPECT_EQ(checker.type, BoardType::kCheckerboard);
  EXPECT_EQ(checker.CornerCount(), 54);
  EXPECT_EQ(checker.Spec(), "checkerboard:9x6:25");
  // Inner corner (col 2, row 1) sits two and one squares from the first, which is one square
  // in from the pattern's top-left.
  EXPECT_TRUE(checker.CornerInPage(1 * 9 + 2).isApprox(Eigen::Vector3d(0.075, 0.05, 0)));
  EXPECT_TRUE(checker.PatternSizeMm().isApprox(Eigen::Vector2d(250, 175)));

  const Board charuco = ParseBoard("charuco:5x7:30:22");
  EXPECT_EQ(charuco.CornerCount(), 24);
  EXPECT_EQ(charuco.dictionary, "DICT_4X4_50");

  const Board grid = ParseBoard("aprilgrid:6x6:30:0.3");
  EXPECT_EQ(grid.CornerCount(), 144);
  EXPECT_EQ(grid.family, "tag36h11");
  // Kalibr's layout: tag 0 at the bottom-left, one spacing (9 mm) in from the pattern edge.
  const Eigen::Vector2d size = grid.PatternSizeMm();
  EXPECT_NEAR(size.x(), 6 * 39 + 9, 1e-9);
  EXPECT_TRUE(grid.CornerInPage(0).isApprox(Eigen::Vector3d(0.009, (size.y() - 9) * 1e-3, 0)));
  EXPECT_TRUE(grid.CornerInPage(4 * 1 + 3).isApprox(  // tag 1's top-left
      Eigen::Vector3d(0.009 + 0.039, (size.y() - 9 - 30) * 1e-3, 0)));
}

TEST(BoardTest, WrongSpecsSayWhatIsExpected) {
  EXPECT_NE(ErrorOf("checkerboard:9x:25").find("'9x' is not a size; expected COLSxROWS"),
            std::string::npos)
      << ErrorOf("checkerboard:9x:25");
  EXPECT_NE(ErrorOf("checkerboard:9x6").find("expected checkerboard:COLSxROWS:SQUARE_MM"),
            std::string::npos);
  EXPECT_NE(ErrorOf("checkerboard:9x6:-3").find("square_mm must be positive"), std::string::npos);
  EXPECT_NE(ErrorOf("checkerboard:6x6:25").find("ambiguous"), std::string::npos);
  EXPECT_NE(ErrorOf("charuco:5x7:30:40").find("marker_mm"), std::string::npos);
  EXPECT_NE(ErrorOf("charuco:5x7:30:22:DICT_9X9").find("unknown dictionary"), std::string::npos);
  EXPECT_NE(ErrorOf("charuco:20x20:30:22:DICT_4X4_50").find("has 50 markers"), std::string::npos);
  EXPECT_NE(ErrorOf("aprilgrid:6x6:30:0.1").find("tag_spacing"), std::string::npos);
  EXPECT_NE(ErrorOf("aprilgrid:6x6:30:0.3:tag99h1").find("not supported"), std::string::npos);
  EXPECT_NE(ErrorOf("/no/such/board.yaml").find("neither a board file nor an inline spec"),
            std::string::npos);
}

TEST(BoardTest, BoardFilesParseAndNameTheBadKey) {
  // Each file's values, read back in the inline form (the files' own numbers).
  const std::vector<std::pair<const char*, const char*>> files = {
      {"checkerboard_9x6_25mm.yaml", "checkerboard:9x6:25"},
      {"charuco_5x7_30mm.yaml", "charuco:5x7:30:22:DICT_4X4_50"},
      {"aprilgrid_6x6_30mm.yaml", "aprilgrid:6x6:30:0.3:tag36h11"}};
  for (const auto& [name, spec] : files) {
    const std::string path = std::string(GAITKIT_SOURCE_DIR) + "/calib/boards/" + name;
    Board board;
    ASSERT_NO_THROW(board = ParseBoard(path)) << path;
    EXPECT_EQ(board.Spec(), spec) << path;
    EXPECT_EQ(board.margin_mm, 10) << path;
  }
  const auto dir = TempDir("files");
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "type: checkerboard\ncols: 9\nrows: 6\nsquare_mm: 25\nsquare_size: 3\n";
  try {
    ParseBoard(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("square_size"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  std::ofstream(bad) << "type: checkerboard\ncols: 9\nrows: 6\nsquare_mm: zero\n";
  try {
    ParseBoard(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:4: square_mm"), std::string::npos) << e.what();
  }
}

// Our ChArUco drawing (used for the printed targets and the tests' renders) must be OpenCV's
// board, or detection would assign the wrong ids.
TEST(BoardTest, CharucoDrawingMatchesOpenCv) {
  Board board = ParseBoard("charuco:7x5:20:15:DICT_5X5_100");
  board.margin_mm = 0;
  const double px_per_mm = 5;  // 100 px squares, 12.5 px marker cells: exact pixel edges
  const cv::Mat ours = RenderBoardImage(board, px_per_mm);
  cv::Mat theirs;
  MakeCharucoBoard(board)->draw(ours.size(), theirs, 0, 1);
  cv::Mat diff;
  cv::absdiff(ours, theirs, diff);
  // Marker cells of 12.5 px round differently at their edges: one-pixel seams along the
  // cell edges make ~4900 px. One wrongly drawn marker (half its 49 cells of 156 px) adds
  // ~3800, so 6000 catches it.
  std::printf("ChArUco drawing: %d of %d pixels differ from OpenCV's\n",
              cv::countNonZero(diff > 128), ours.rows * ours.cols);
  EXPECT_LT(cv::countNonZero(diff > 128), 6000) << "differing pixels";
  EXPECT_EQ(ours.size(), cv::Size(700, 500));
}

TEST(BoardTest, PrintableTargetsHaveTheStatedSize) {
  const auto dir = TempDir("targets");
  Board board = ParseBoard("checkerboard:9x6:25");  // 250 x 175 mm + 10 mm margins
  const std::string png = (dir / "board.png").string();
  WriteBoardTarget(board, png, 300, false);
  const cv::Mat image = cv::imread(png, cv::IMREAD_GRAYSCALE);
  // 270 mm at 300 dpi = 3188.98 px; every edge lands on the nearest pixel.
  EXPECT_EQ(image.cols, 3189);
  EXPECT_EQ(image.rows, static_cast<int>(std::lround(195 / 25.4 * 300)));
  // The first square (black) spans 10..35 mm.
  EXPECT_EQ(image.at<uchar>(static_cast<int>(20 / 25.4 * 300), static_cast<int>(20 / 25.4 * 300)),
            0);
  EXPECT_EQ(image.at<uchar>(static_cast<int>(20 / 25.4 * 300), static_cast<int>(40 / 25.4 * 300)),
            255);
  // The PNG states its size: pHYs right after IHDR, 11811 px/m (300 dpi), with a valid CRC
  // (cv::imread above would have failed on a broken chunk).
  std::ifstream png_in(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(png_in)),
                          std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 54u);
  EXPECT_EQ(bytes.substr(37, 4), "pHYs");
  EXPECT_EQ(bytes.substr(41, 4), std::string("\0\0\x2e\x23", 4));  // 11811
  EXPECT_THROW(WriteBoardTarget(board, png, 300, false), Error);   // exists, no --force
  EXPECT_THROW(WriteBoardTarget(board, (dir / "board.svg").string(), 300, false), Error);
  EXPECT_THROW(WriteBoardTarget(board, (dir / "b.png").string(), 10, false), Error);

  const std::string pdf = (dir / "board.pdf").string();
  WriteBoardTarget(board, pdf, 300, false);
  std::ifstream in(pdf, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("%PDF-1.4", 0), 0u);
  // 270 x 195 mm in points (1/72 in).
  EXPECT_NE(text.find("/MediaBox [0 0 765.3543 552.7559]"), std::string::npos);
  // The 35 black squares of a 10 x 7 checkerboard, each one rectangle.
  std::size_t squares = 0;
  for (std::size_t at = text.find(" re\n"); at != std::string::npos;
       at = text.find(" re\n", at + 1)) {
    ++squares;
  }
  EXPECT_EQ(squares, 35u);
  // The cross-reference offsets point at the objects.
  const std::size_t xref = std::stoul(text.substr(text.rfind("startxref") + 10));
  EXPECT_EQ(text.compare(xref, 4, "xref"), 0);
}

}  // namespace
}  // namespace gaitkit
