# One library per module (src/<module>/CMakeLists.txt); dependencies point one way:
#   core <- coefficients <- models <- manoeuvres <- identification
#   core <- integrators  <- manoeuvres
#   core <- trials <- characteristics;  core <- verification
#   identification, prediction, analysis, estimation, verification <- workflows (docs/architecture.md)
foreach(module core coefficients trials integrators models characteristics verification manoeuvres
               identification estimation analysis prediction workflows plotting)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST SHIPFIT_EXCLUDE_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

# shipfit::shipfit: the whole library (every module built here), for find_package(shipfit) users.
add_library(shipfit_shipfit INTERFACE)
add_library(shipfit::shipfit ALIAS shipfit_shipfit)
set_target_properties(shipfit_shipfit PROPERTIES EXPORT_NAME shipfit)
foreach(module core coefficients trials integrators models characteristics verification manoeuvres
               identification estimation analysis prediction workflows plotting)
  if(TARGET shipfit_${module})
    target_link_libraries(shipfit_shipfit INTERFACE shipfit::${module})
  endif()
endforeach()
install(TARGETS shipfit_shipfit EXPORT shipfitTargets)
