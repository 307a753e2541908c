shipfit_add_library(core SOURCES core.cc file.cc json.cc DEPS Eigen3::Eigen)
