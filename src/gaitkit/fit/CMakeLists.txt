gaitkit_add_library(
    fit SOURCES leg_fit.cc banded_covariance.cc DEPS gaitkit::geometry gaitkit::util Ceres::ceres Eigen3::Eigen)
