# shipfit_add_library(<module> SOURCES ... DEPS ... PRIVATE_DEPS ...)
# One static library per module, named shipfit_<module> with ALIAS shipfit::<module>.
function(shipfit_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target shipfit_${module})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(shipfit::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SHIPFIT_SANITIZE)
    # A sanitized static library needs the sanitizer runtime wherever it is linked, also in a
    # project that finds the installed package (tests/install): carried by the exported target.
    string(REPLACE ";" "," shipfit_link_sanitizers "${SHIPFIT_SANITIZE}")
    target_link_options(${target} INTERFACE -fsanitize=${shipfit_link_sanitizers})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  install(TARGETS ${target} EXPORT shipfitTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# shipfit_add_test(<name> SOURCES ... DEPS ...)
function(shipfit_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} shipfit_test_utilities GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SHIPFIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
