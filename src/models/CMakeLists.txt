# The model families behind one interface (models/model.h): one folder per family, one line each
# in registry.cc.
shipfit_add_library(models
  SOURCES model.cc registry.cc linear_analysis.cc abkowitz/abkowitz_model.cc mmg/mmg_model.cc
          harbour/harbour_model.cc
  DEPS shipfit::coefficients Ceres::ceres)
