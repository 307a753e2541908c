# The Python package shipfit (docs/python.md): the pybind11 extension _shipfit plus the pure-Python
# package, assembled in ${CMAKE_BINARY_DIR}/python/shipfit so that PYTHONPATH=build/python imports
# it from the build tree; `cmake --install` puts it into the interpreter's dist-/site-packages.

# numpy is needed at run time (the arrays); without it the package is switched off.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _shipfit_numpy
                OUTPUT_QUIET ERROR_QUIET)
if(NOT _shipfit_numpy EQUAL 0)
  message(STATUS "SHIPFIT_BUILD_PYTHON switched off: ${Python_EXECUTABLE} has no numpy "
                 "(apt-get install python3-numpy)")
  set(SHIPFIT_BUILD_PYTHON OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "Python package shipfit: ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}")

set(SHIPFIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set(SHIPFIT_PYTHON_PACKAGE_DIR ${SHIPFIT_PYTHON_DIR}/shipfit)

pybind11_add_module(_shipfit src/module.cc)
# The workflows are the functions the command line calls: the package returns what its files hold.
target_link_libraries(_shipfit PRIVATE shipfit::workflows shipfit::shipfit)
target_include_directories(_shipfit PRIVATE ${CMAKE_BINARY_DIR}/generated)
set_target_properties(_shipfit PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${SHIPFIT_PYTHON_PACKAGE_DIR}
  LIBRARY_OUTPUT_DIRECTORY_RELEASE ${SHIPFIT_PYTHON_PACKAGE_DIR}
  LIBRARY_OUTPUT_DIRECTORY_DEBUG ${SHIPFIT_PYTHON_PACKAGE_DIR}
  LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO ${SHIPFIT_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied into the build tree whenever they change.
set(_shipfit_py_files __init__.py __init__.pyi py.typed distributed.py distributed_bench.py)
set(_shipfit_py_outputs)
foreach(f ${_shipfit_py_files})
  add_custom_command(OUTPUT ${SHIPFIT_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/shipfit/${f}
            ${SHIPFIT_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shipfit/${f}
    COMMENT "python/shipfit/${f}")
  list(APPEND _shipfit_py_outputs ${SHIPFIT_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(shipfit_python_files ALL DEPENDS ${_shipfit_py_outputs})
add_dependencies(_shipfit shipfit_python_files)
# `make shipfit_python`: the whole package.
add_custom_target(shipfit_python DEPENDS _shipfit shipfit_python_files)

# Install: <prefix>/lib/python3.X/dist-packages on Debian (on sys.path for /usr/local), else
# site-packages; override with -DSHIPFIT_PYTHON_INSTALL_DIR=... (relative to the prefix, or absolute).
if(Python_SITEARCH MATCHES "dist-packages")
  set(_shipfit_site "dist-packages")
else()
  set(_shipfit_site "site-packages")
endif()
set(SHIPFIT_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_shipfit_site}"
    CACHE STRING "Where cmake --install puts the Python package shipfit")
install(TARGETS _shipfit LIBRARY DESTINATION ${SHIPFIT_PYTHON_INSTALL_DIR}/shipfit)
foreach(f ${_shipfit_py_files})
  install(FILES shipfit/${f} DESTINATION ${SHIPFIT_PYTHON_INSTALL_DIR}/shipfit)
endforeach()

# pytest through ctest (python3-pytest); fails when pytest fails.
if(BUILD_TESTING)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _shipfit_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_shipfit_pytest EQUAL 0)
    add_test(NAME python_tests
             COMMAND ${Python_EXECUTABLE} -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_tests PROPERTIES
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${SHIPFIT_PYTHON_DIR};SHIPFIT_TOOL=$<TARGET_FILE:shipfit>;SHIPFIT_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
      TIMEOUT 900 LABELS python)
  else()
    message(STATUS "python_tests not added: ${Python_EXECUTABLE} has no pytest (apt-get install python3-pytest)")
  endif()
endif()
