# Installs shipfit into a scratch prefix and builds an outside project against find_package(shipfit).
add_test(NAME install.FindPackageConsumer
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.FindPackageConsumer PROPERTIES TIMEOUT 600)
