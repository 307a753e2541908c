shipfit_add_test(verification_test SOURCES convergence_test.cc DEPS shipfit::verification)
