# Manoeuvre characteristics from a Trajectory (turning circle, zigzag, pull-out, stopping), the typed
# ManoeuvreCharacteristics with its metric table and JSON encoders, and the IMO
# MSC.137(76) criteria; docs/characteristics.md.
shipfit_add_library(characteristics
  SOURCES crossings.cc manoeuvre_frame.cc imo.cc turning.cc zigzag.cc pullout.cc stopping.cc
  characteristics.cc
  DEPS shipfit::trials
  PRIVATE_DEPS Eigen3::Eigen)
