# One library per module (src/<module>/CMakeLists.txt); dependencies point one way:
#   core <- coefficients <- models <- manoeuvres <- identification
#   core <- integrators  <- manoeuvres
#   core <- trials <- characteristics;  core <- verification
foreach(module core coefficients trials integrators models characteristics verification manoeuvres
               identification estimation analysis plotting)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST SHIPFIT_EXCLUDE_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
