shipfit_add_library(identification SOURCES fit_problem.cc fit_report.cc fit_solve.cc identify.cc options.cc regression.cc
                    summary.cc
                    DEPS shipfit::manoeuvres shipfit::trials Ceres::ceres)
