gaitkit_add_library(detect SOURCES color_blob_detector.cc tag_detection.cc blurred_tag_match.cc smear_matting.cc DEPS
                        gaitkit::camera gaitkit::geometry gaitkit::util Eigen3::Eigen ${OpenCV_LIBS})
