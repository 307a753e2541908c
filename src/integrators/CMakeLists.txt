shipfit_add_library(integrators SOURCES tableau.cc DEPS shipfit::core)
