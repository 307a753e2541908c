shipfit_add_library(manoeuvres SOURCES manoeuvre.cc inputs.cc simulate.cc
                    DEPS shipfit::models shipfit::integrators shipfit::trials shipfit::characteristics)
