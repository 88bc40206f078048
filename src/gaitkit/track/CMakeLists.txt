gaitkit_add_library(track SOURCES color_marker_tracker.cc tag_marker_tracker.cc tag_plane_pose.cc
                    DEPS gaitkit::detect gaitkit::camera gaitkit::geometry gaitkit::util ${OpenCV_LIBS})
# The frame loop (decoding through video/): one source per line.
target_sources(gaitkit_track PRIVATE track_video.cc)
# Colour gates learned from the video before tracking (issue 12).
target_sources(gaitkit_track PRIVATE colour_gate_learner.cc)
target_link_libraries(gaitkit_track PUBLIC gaitkit::video)
