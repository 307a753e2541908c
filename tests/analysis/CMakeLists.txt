shipfit_add_test(analysis_test SOURCES sensitivity_test.cc uncertainty_test.cc characteristics_table_test.cc
                 DEPS shipfit::analysis)
# `shipfit sensitivity` and `shipfit uncertainty` run end to end through the built tool.
shipfit_add_test(analysis_commands_test SOURCES commands_test.cc DEPS shipfit::core)
add_dependencies(analysis_commands_test shipfit)
