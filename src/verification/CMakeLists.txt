shipfit_add_library(verification SOURCES convergence.cc DEPS shipfit::core)
