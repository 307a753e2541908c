shipfit_add_test(estimation_test SOURCES clarke1983_test.cc rudder_lift_test.cc fill_test.cc
                 DEPS shipfit::estimation shipfit::models)
# `shipfit fill`, `verify` and `validate` run end to end through the built tool.
shipfit_add_test(estimation_commands_test SOURCES commands_test.cc DEPS shipfit::coefficients)
add_dependencies(estimation_commands_test shipfit)
