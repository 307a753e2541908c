# The fuzz targets of docs/reliability.md: one per reader of user input, each with a seed corpus in
# corpus/<name>/ and, for the XML and JSON readers, a dictionary <name>.dict.
#   SHIPFIT_FUZZ=ON (clang): libFuzzer targets; with BUILD_TESTING each runs SHIPFIT_FUZZ_RUNS inputs
#     as the test fuzz.<name>; scripts/fuzz.sh runs them for longer.
#   otherwise (the ordinary test suite, any compiler): the same targets linked with replay_main.cc,
#     which runs the seeds and SHIPFIT_FUZZ_RUNS deterministic mutations as the test fuzz_replay.<name>.
function(shipfit_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;INCLUDES" ${ARGN})
  set(target fuzz_${name})
  set(dict)
  set(dict_file)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict_file ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  if(NOT SHIPFIT_FUZZ)
    add_executable(${target} ${ARG_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS})
    target_compile_definitions(${target} PRIVATE SHIPFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    add_test(NAME fuzz_replay.${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${SHIPFIT_FUZZ_RUNS} 1 ${dict_file})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
    return()
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${target} PRIVATE SHIPFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  if(BUILD_TESTING)
    # New inputs go to a scratch folder (emptied first, so a run is reproducible), never into the
    # seed corpus; a crashing input is saved under artifacts/.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    add_test(NAME fuzz.${name}
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' '${artifacts}' && exec \"$0\" \"$@\""
                     $<TARGET_FILE:${target}> -runs=${SHIPFIT_FUZZ_RUNS} -seed=1 -timeout=10 -rss_limit_mb=2048
                     -print_final_stats=1 -artifact_prefix=${artifacts}/${name}- ${dict}
                     ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 900 LABELS fuzz)
  endif()
endfunction()

shipfit_add_fuzzer(database SOURCES fuzz_database.cc DEPS shipfit::coefficients)
shipfit_add_fuzzer(json SOURCES fuzz_json.cc DEPS shipfit::core)
if(TARGET shipfit_trials)
  shipfit_add_fuzzer(trial_csv SOURCES fuzz_trial_csv.cc DEPS shipfit::trials)
endif()
if(TARGET shipfit_manoeuvres)
  shipfit_add_fuzzer(manoeuvre_spec SOURCES fuzz_manoeuvre_spec.cc DEPS shipfit::manoeuvres)
endif()

# The study reader (shipfit/workflows/study.h).
if(TARGET shipfit_workflows)
  shipfit_add_fuzzer(study SOURCES fuzz_study.cc DEPS shipfit::workflows)
endif()

# The scenario reader of the desktop application (gui/scenario.h), when it is built.
if(TARGET shipfit_gui)
  shipfit_add_fuzzer(scenario SOURCES fuzz_scenario.cc DEPS shipfit_gui)
endif()
