shipfit_add_test(models_test SOURCES abkowitz_model_test.cc mmg_model_test.cc harbour_model_test.cc
                 toy_family_test.cc
                 DEPS shipfit::manoeuvres shipfit::analysis shipfit::prediction shipfit::workflows Ceres::ceres)
