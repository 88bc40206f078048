gaitkit_add_library(
    fit SOURCES leg_fit.cc
    pose_determination.cc
    banded_covariance.cc
    trial_fit.cc
    DEPS gaitkit::track gaitkit::geometry gaitkit::util Ceres::ceres Eigen3::Eigen)
