# Video in and out for the frame loops: decoding (FFmpeg's libraries) on its own thread,
# encoding through an ffmpeg process, and the decoded frames kept for the overlay. One source
# per line.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
gaitkit_add_library(video
  SOURCES
    compact_frame.cc
    frame_cache.cc
    frame_reader.cc
    huge_page_allocator.cc
    piped_video_writer.cc
    video_decoder.cc
  DEPS gaitkit::util ${OpenCV_LIBS} Threads::Threads)
target_link_libraries(gaitkit_video PRIVATE PkgConfig::LIBAV)
