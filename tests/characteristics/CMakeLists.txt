shipfit_add_test(characteristics_test
  SOURCES crossings_test.cc imo_test.cc turning_test.cc zigzag_test.cc pullout_test.cc stopping_test.cc
  DEPS shipfit::characteristics)
