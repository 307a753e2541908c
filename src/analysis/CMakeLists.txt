shipfit_add_library(analysis SOURCES manoeuvre_characteristics.cc sensitivity.cc uncertainty.cc
                    DEPS shipfit::manoeuvres shipfit::characteristics Threads::Threads)
