# Video in and out for the frame loops: decoding on its own thread, encoding through an ffmpeg
# process, and the decoded frames kept for the overlay. One source per line.
find_package(Threads REQUIRED)
gaitkit_add_library(video
  SOURCES
    frame_cache.cc
    frame_reader.cc
    huge_page_allocator.cc
    piped_video_writer.cc
  DEPS gaitkit::util ${OpenCV_LIBS} Threads::Threads)
