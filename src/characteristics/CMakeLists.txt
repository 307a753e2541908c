# Manoeuvre characteristics from a Trajectory (turning circle, zigzag, pull-out) and the IMO
# MSC.137(76) criteria; docs/characteristics.md.
shipfit_add_library(characteristics
  SOURCES crossings.cc manoeuvre_frame.cc imo.cc turning.cc zigzag.cc pullout.cc stopping.cc
  DEPS shipfit::trials
  PRIVATE_DEPS Eigen3::Eigen)
