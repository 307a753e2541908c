shipfit_add_test(prediction_test SOURCES predict_test.cc sea_trials_test.cc windows_test.cc trial_manoeuvre_test.cc DEPS shipfit::prediction shipfit::identification)
# `shipfit predict` end to end through the built tool.
shipfit_add_test(prediction_command_test SOURCES command_test.cc DEPS shipfit::trials)
add_dependencies(prediction_command_test shipfit)
