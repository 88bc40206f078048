// The progress line's text: frames done, rate and time left, worked by hand.

#include "gaitkit/util/progress.h"

#include <gtest/gtest.h>

TEST(Progress, LineGivesFramesRateAndTimeLeft) {
  // 150 of 600 frames in 2.5 s: 60 fps, 450 frames left = 7.5 s, shown rounded as 0:08.
  const std::string line = gaitkit::Progress::Line("track clip.mp4", 150, 600, 2.5);
  EXPECT_NE(line.find("150/600 frames"), std::string::npos) << line;
  EXPECT_NE(line.find(" 25%"), std::string::npos) << line;
  EXPECT_NE(line.find("60 fps"), std::string::npos) << line;
  EXPECT_NE(line.find("0:08 left"), std::string::npos) << line;
  // 5400 frames at 20 fps after 10 s: 200 done, 260 s left = 4:20.
  EXPECT_NE(gaitkit::Progress::Line("x", 200, 5400, 10).find("4:20 left"), std::string::npos);
  // Unknown total: no bar and no time left, only count and rate.
  const std::string open = gaitkit::Progress::Line("x", 90, 0, 3);
  EXPECT_NE(open.find("90 frames  30 fps"), std::string::npos) << open;
  EXPECT_EQ(open.find("left"), std::string::npos) << open;
  // Nothing done yet: no rate, so no time left is claimed.
  EXPECT_NE(gaitkit::Progress::Line("x", 0, 100, 0).find("--:-- left"), std::string::npos);
}
