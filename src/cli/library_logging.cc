#include "cli/library_logging.h"

#include <glog/logging.h>

#include <cstdlib>
#include <opencv2/core/utils/logger.hpp>

#include "gaitkit/video/video_decoder.h"

namespace gaitkit::cli {

void SetLibraryLogging(const char* argv0, bool verbose) {
  // OpenCV reads these when its video backends first load, which is after this call. An
  // explicit setting in the environment wins (overwrite = 0).
  // AV_LOG_QUIET is -8; AV_LOG_WARNING is 24.
  setenv("OPENCV_FFMPEG_LOGLEVEL", verbose ? "24" : "-8", 0);
  SetDecoderLogging(verbose);  // our own decoding (video/video_decoder.h)
  // GStreamer's own debug output (its warnings reach OpenCV's logger, silenced below).
  setenv("GST_DEBUG", verbose ? "2" : "0", 0);
  cv::utils::logging::setLogLevel(verbose ? cv::utils::logging::LOG_LEVEL_WARNING
                                          : cv::utils::logging::LOG_LEVEL_SILENT);
  // glog: initialised, so Ceres does not print "Logging before InitGoogleLogging"; only
  // errors and worse unless verbose (Ceres reports failures to us through its summary).
  FLAGS_logtostderr = true;
  FLAGS_minloglevel = verbose ? google::GLOG_INFO : google::GLOG_ERROR;
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging(argv0);
}

}  // namespace gaitkit::cli
