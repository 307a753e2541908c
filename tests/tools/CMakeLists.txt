shipfit_add_test(cli_test SOURCES cli_test.cc reliability_cli_test.cc newcomer_cli_test.cc DEPS shipfit::coefficients shipfit::trials)
add_dependencies(cli_test shipfit)
