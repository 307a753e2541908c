shipfit_add_library(models SOURCES abkowitz_model.cc linear_analysis.cc DEPS shipfit::coefficients)
