gaitkit_add_library(dynamics
  SOURCES body_inertia.cc energy.cc leg_model.cc metabolic.cc newton_euler.cc power.cc
          measured_motion.cc savitzky_golay.cc trial_energetics.cc
          trial_energy.cc
  DEPS gaitkit::geometry gaitkit::util Eigen3::Eigen)
