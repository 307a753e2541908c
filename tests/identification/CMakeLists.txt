shipfit_add_test(identification_test SOURCES identify_test.cc mmg_identify_test.cc options_test.cc sea_trial_fit_test.cc robust_covariance_test.cc subset_selection_test.cc
                 DEPS shipfit::identification)
