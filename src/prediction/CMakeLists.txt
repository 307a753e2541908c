shipfit_add_library(prediction SOURCES predict.cc trial_manoeuvre.cc DEPS shipfit::manoeuvres shipfit::analysis)
