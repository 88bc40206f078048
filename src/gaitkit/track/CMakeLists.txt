gaitkit_add_library(track SOURCES color_marker_tracker.cc tag_marker_tracker.cc tag_plane_pose.cc
                    DEPS gaitkit::detect gaitkit::camera gaitkit::geometry gaitkit::util ${OpenCV_LIBS})
# The frame loop (decoding through video/): one source per line.
target_sources(gaitkit_track PRIVATE track_video.cc)
target_link_libraries(gaitkit_track PUBLIC gaitkit::video)
