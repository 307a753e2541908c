shipfit_add_library(identification SOURCES identify.cc regression.cc
                    DEPS shipfit::manoeuvres shipfit::trials Ceres::ceres Threads::Threads)
