// Speed of `gaitkit track` against decoding alone, measured in one run on the same video
// (DESIGN.md §8): frames per second of cv::VideoCapture::read alone, and of the whole
// TrackVideo (decode, detect, track, map to the plane), interleaved in each iteration so a
// machine's changing load falls on both alike. Goals of the tracking issue: colour markers
// >= 0.8 and AprilTags >= 0.5 of decode-only frames per second at 720p.
//
// `ratio` is from wall-clock time, `ratio_cpu` from the process's CPU time (steadier on a
// loaded machine).
//
//   colour: sample_videos/dove_slow with calib/sample_camera.yaml + calib/sample_plane.yaml
//   tags:   sample_videos/robot_walk with the plane from its truth.json (as the tests do)

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "gaitkit/config/stage_models.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/pipeline/synth_run.h"
#include "gaitkit/track/track_video.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/track/tag_marker_tracker.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// CPU time of the whole process (every thread, FFmpeg's decoding threads included): the
// work done, which other programs' load on a shared machine does not inflate as it does
// wall time.
double ProcessCpuS() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

fs::path Source(const std::string& relative) { return fs::path(GAITKIT_SOURCE_DIR) / relative; }

int DecodeAll(const fs::path& video) {
  cv::VideoCapture capture(video.string());
  cv::Mat frame;
  int frames = 0;
  while (capture.read(frame)) ++frames;
  return frames;
}

void TrackVersusDecode(benchmark::State& state, const gaitkit::Subject& subject,
                       const gaitkit::WalkingPlane& plane, const fs::path& video, double goal) {
  double decode_s = 0, track_s = 0, decode_cpu_s = 0, track_cpu_s = 0;
  int decode_frames = 0, track_frames = 0;
  double tracked_fraction = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double c0 = ProcessCpuS();
    decode_frames += DecodeAll(video);
    const auto t1 = Clock::now();
    const double c1 = ProcessCpuS();
    gaitkit::TrackReport report;
    benchmark::DoNotOptimize(
        gaitkit::TrackVideo(gaitkit::TrackModelOf(subject), plane, video, &report));
    const auto t2 = Clock::now();
    const double c2 = ProcessCpuS();
    decode_cpu_s += c1 - c0;
    track_cpu_s += c2 - c1;
    track_frames += report.frames_read;
    tracked_fraction = report.tracked_fraction;
    decode_s += std::chrono::duration<double>(t1 - t0).count();
    track_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t1).count());
  }
  const double decode_fps = decode_frames / decode_s, track_fps = track_frames / track_s;
  state.counters["decode_fps"] = decode_fps;
  state.counters["track_fps"] = track_fps;
  state.counters["ratio"] = track_fps / decode_fps;  // wall clock
  state.counters["ratio_cpu"] = (track_frames / track_cpu_s) / (decode_frames / decode_cpu_s);
  state.counters["goal"] = goal;
  state.counters["tracked_fraction"] = tracked_fraction;
}

void BM_TrackColourDoveSlow(benchmark::State& state) {
  const gaitkit::Subject dove = gaitkit::LoadSubject(gaitkit::DefaultDoveSubjectPath());
  const gaitkit::WalkingPlane plane =
      gaitkit::ReadPlaneFile(Source("calib/sample_plane.yaml").string());
  TrackVersusDecode(state, dove, plane, Source("sample_videos/dove_slow/video.mp4"), 0.8);
}
BENCHMARK(BM_TrackColourDoveSlow)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_TrackTagsRobotWalk(benchmark::State& state) {
  const gaitkit::Subject robot = gaitkit::LoadSubject(Source("pipelines/robot.yaml"));
  const gaitkit::WalkingPlane plane =
      gaitkit::ReadTruthWalkingPlane(Source("sample_videos/robot_walk/truth.json"));
  TrackVersusDecode(state, robot, plane, Source("sample_videos/robot_walk/video.mp4"), 0.5);
}
BENCHMARK(BM_TrackTagsRobotWalk)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

// Where the tag tracker's time goes: its searches per frame (whole-frame fall-backs, windows
// and the share of the frame's pixels they cover) and its own time per frame beside the
// decode's, on robot_walk.
void BM_TagTrackerSearches(benchmark::State& state) {
  const gaitkit::Subject robot = gaitkit::LoadSubject(Source("pipelines/robot.yaml"));
  const gaitkit::WalkingPlane plane =
      gaitkit::ReadTruthWalkingPlane(Source("sample_videos/robot_walk/truth.json"));
  const fs::path video = Source("sample_videos/robot_walk/video.mp4");
  // Pixels per metre near the image centre, as TrackVideo takes it.
  const Eigen::Vector2d centre(plane.camera.width_px / 2.0, plane.camera.height_px / 2.0);
  const Eigen::Vector2d p = plane.PixelToPlane(centre);
  gaitkit::TagTrackerOptions options;
  options.detector = robot.apriltag;
  options.px_per_m =
      (plane.PlaneToPixel(p + Eigen::Vector2d(0.01, 0)) - plane.PlaneToPixel(p)).norm() / 0.01;
  options.fps = 60;
  double decode_s = 0, tracker_s = 0;
  gaitkit::TagTrackerStats stats;
  for (auto _ : state) {
    gaitkit::TagMarkerTracker tracker(robot.markers, robot.chain, options);
    cv::VideoCapture capture(video.string());
    cv::Mat frame;
    double iteration_s = 0;
    for (;;) {
      const auto t0 = Clock::now();
      if (!capture.read(frame)) break;
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(tracker.Track(frame));
      const auto t2 = Clock::now();
      decode_s += std::chrono::duration<double>(t1 - t0).count();
      iteration_s += std::chrono::duration<double>(t2 - t1).count();
    }
    tracker_s += iteration_s;
    stats = tracker.Stats();
    state.SetIterationTime(iteration_s);
  }
  const double frames = stats.frames * static_cast<double>(state.iterations());
  state.counters["decode_ms_per_frame"] = 1e3 * decode_s / frames;
  state.counters["tracker_ms_per_frame"] = 1e3 * tracker_s / frames;
  state.counters["full_frame_searches"] = stats.full_frame_searches;
  state.counters["windows_per_frame"] = double(stats.windows_searched) / stats.frames;
  state.counters["window_share_of_frame"] =
      stats.window_px / stats.frames / (plane.camera.width_px * plane.camera.height_px);
  state.counters["rejected"] =
      stats.rejected_gate + stats.rejected_size + stats.rejected_link + stats.rejected_margin;
}
BENCHMARK(BM_TagTrackerSearches)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
