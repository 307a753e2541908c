shipfit_add_test(integrators_test SOURCES integrator_test.cc DEPS shipfit::integrators)
