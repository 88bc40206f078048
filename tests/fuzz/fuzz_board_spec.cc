// libFuzzer target: inline board specs (ParseBoard: checkerboard:9x6:25, charuco:..., aprilgrid:...).
#include <algorithm>

#include "fuzz_input.h"
#include "gaitkit/camera/board.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  // A spec naming a file is LoadBoardFile's (fuzz_board_file); keep off the filesystem.
  if (spec.find('/') != std::string::npos || spec.find('.') == 0) return 0;
  gaitkit::fuzz::ExpectErrorOrSuccess([&] { (void)gaitkit::ParseBoard(spec); });
  return 0;
}
