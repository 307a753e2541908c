shipfit_add_library(trials SOURCES trajectory.cc DEPS shipfit::core)
