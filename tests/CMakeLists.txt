add_library(shipfit_test_utilities STATIC test_utilities/test_paths.cc test_utilities/run_shipfit.cc)
target_include_directories(shipfit_test_utilities PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipfit_test_utilities PUBLIC shipfit::core GTest::gtest)
target_compile_definitions(shipfit_test_utilities PRIVATE
  SHIPFIT_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}"
  SHIPFIT_BINARY_DIR_DEFAULT="${PROJECT_BINARY_DIR}")

foreach(module core coefficients trials integrators models characteristics verification manoeuvres
               identification estimation analysis prediction workflows plotting tools install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST SHIPFIT_EXCLUDE_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

# The code's shape (docs/architecture.md): no function in src/, tools/, gui/ or python/src/ over 120 lines, no
# command file over 250 lines. A lexical scan in Python (Debian python3, installed with the rest).
find_program(SHIPFIT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SHIPFIT_PYTHON3)
  find_program(SHIPFIT_PYTHON3 NAMES python3)
endif()
if(SHIPFIT_PYTHON3)
  add_test(NAME function_lengths
           COMMAND ${SHIPFIT_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py
                   src tools gui python/src --max-lines 120 --max-file-lines 250 --file-glob "tools/commands/*.cc"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
if(SHIPFIT_PYTHON3)
  add_test(NAME function_lengths_self_test
           COMMAND ${SHIPFIT_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --self-test)
endif()

# Every XML file the project ships (found by git ls-files or find) is well-formed XML 1.0 and valid
# against its schema in docs/ (database.xsd, study.xsd), and so is the XML `shipfit fill` writes
# (issue 20). Needs xmllint (Debian libxml2-utils) and python3.
if(TARGET shipfit)
  add_test(NAME xml.shipped_files_well_formed_and_valid
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xml/check_xml.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:shipfit>)
else()
  add_test(NAME xml.shipped_files_well_formed_and_valid
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xml/check_xml.sh ${PROJECT_SOURCE_DIR})
endif()
