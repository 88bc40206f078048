#pragma once

// DLTdv's 2D points, the flat CSV export `<prefix>xypts.csv` (DLTdv8; DLTdv5-7 write the
// same layout). One header line names the columns point-major, camera-minor:
//
//   pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,pt2_cam1_X,...
//
// then one line per video frame (line 2 is frame 1, which is our frame 0) with NaN where a
// point was not digitised. There is no frame column and no frame rate. (DLTdv8's sparse
// tab-separated save, xypts.tsv, is a different layout; export the CSV.)
//
// Pixel convention, and how it was established: MATLAB's image() puts pixel centres at
// integer coordinates counted from 1, and DLTdv stores the axes' CurrentPoint of the click.
// DLTdv8 shows the video frame as read (VideoReader, row 1 at the top, axis ij): its own
// code indexes the displayed image as image(y, x) (click2centroid.m) and writes network
// detections as 1-based [column, row] (netApply.m), so X = column + 1 and Y = row + 1,
// origin at the TOP-left. DLTdv versions 1-7 drew the frame flipped with `axis xy`
// (redlakeplot.m), so their Y counts from the BOTTOM: Y = height - row (row 0-based).
// Converters between the tools say the same ("flip y ... necessary for DLTdv versions 1-7
// and Argus, set to False for DLTdv8"). So, to OpenCV (0-based, top-left):
//   top (DLTdv8, the default):            u = X - 1, v = Y - 1
//   bottom (DLTdv 5-7, Argus Clicker):    u = X - 1, v = height - Y

#include <filesystem>

#include "gaitkit/io/pixel_points.h"

namespace gaitkit {

enum class DltdvYOrigin { kTop, kBottom };

struct DltdvOptions {
  int camera = 1;                              // 1-based, as in the column names
  DltdvYOrigin y_origin = DltdvYOrigin::kTop;  // kTop: DLTdv8
  int image_height_px = 0;                     // needed for kBottom

  void Check() const;
};

// Points are named "pt1", "pt2", ... (or the names the header uses in place of ptN). Throws
// Error naming the file, line and column, and what was expected, for a header that is not
// DLTdv's, a camera the file lacks, a line of the wrong length or a cell that is not a
// number or NaN.
PixelPoints ReadDltdvXypts(const std::filesystem::path& path, const DltdvOptions& options = {});

}  // namespace gaitkit
