shipfit_add_library(analysis SOURCES manoeuvre_characteristics.cc
                    DEPS shipfit::manoeuvres shipfit::characteristics)
