attcal_module(attitude
  SOURCES closed_form.cpp conventions.cpp direct_solution.cpp fixed_epoch.cpp gauss_helmert.cpp rejection.cpp
  DEPS attcal::core attcal::time Eigen3::Eigen)
