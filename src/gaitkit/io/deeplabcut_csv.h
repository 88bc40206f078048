#pragma once

// DeepLabCut's 2D output as CSV (what analyze_videos writes with save_as_csv=True, or
// analyze_videos_converth5_to_csv; also a labelled-data CollectedData_*.csv). The file is a
// pandas table with MultiIndex columns, written as header rows:
//
//   scorer,DLC_resnet50_doveMay1shuffle1_100000,DLC_resnet50_...,...
//   bodyparts,hip,hip,hip,knee,knee,knee,...
//   coords,x,y,likelihood,x,y,likelihood,...
//   0,512.3,300.1,0.998,530.7,352.9,0.97,...
//
// then one row per frame whose first cell is the frame index. Multi-animal projects add an
// `individuals` row between scorer and bodyparts (unique bodyparts sit under the individual
// `single`). Labelled data has coords x,y only, and the row index is the image: one cell
// "labeled-data/<video>/img0042.png" (DeepLabCut 2.0-2.1) or three cells "labeled-data",
// "<video>", "img0042.png" (2.2 and later); the frame is the number in the image name, which
// is the video frame DeepLabCut extracted it from. Missing values are empty cells (pandas)
// or NaN.
//
// Pixel convention: DeepLabCut's x, y are column and row in the image array, counted from 0
// at the top-left pixel's centre (the labelling GUI and the network output both index the
// numpy image), which is OpenCV's convention: no conversion.

#include <filesystem>
#include <string>

#include "gaitkit/io/pixel_points.h"

namespace gaitkit {

struct DeepLabCutOptions {
  // Multi-animal files: the individual to read. Empty picks the only one (besides `single`)
  // and is an error when there are several.
  std::string individual;
};

// Throws Error naming the file, line and column, and what was expected, for a header that is
// not DeepLabCut's, a coords row other than x, y[, likelihood] per bodypart, a row of the
// wrong length, a cell that is not a number, or a frame that is not a non-negative integer
// (or given twice). A DeepLabCut .h5 file is refused with how to get the CSV.
PixelPoints ReadDeepLabCutCsv(const std::filesystem::path& path,
                              const DeepLabCutOptions& options = {});

}  // namespace gaitkit
