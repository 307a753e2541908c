# Sanitizer and fuzzing builds (docs/reliability.md). Included by the top-level CMakeLists.txt
# before any target is defined, so the flags reach every target: libraries, tests, tools, fuzzers.
#
#   cmake -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHIPFIT_SANITIZE=address,undefined
#   CC=clang CXX=clang++ cmake -B build-fuzz -DSHIPFIT_FUZZ=ON -DSHIPFIT_SANITIZE=address,undefined
#
# scripts/test.sh --sanitize and scripts/fuzz.sh configure, build and run these.
set(SHIPFIT_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty: none")
option(SHIPFIT_FUZZ "Build the libFuzzer targets of fuzz/ and run each briefly as a test (needs clang)" OFF)
set(SHIPFIT_FUZZ_RUNS 3000 CACHE STRING "Inputs each fuzz target executes as a ctest test (SHIPFIT_FUZZ)")

if(SHIPFIT_SANITIZE)
  string(REPLACE ";" "," shipfit_sanitizers "${SHIPFIT_SANITIZE}")
  message(STATUS "shipfit: every target is built with -fsanitize=${shipfit_sanitizers}")
  # An error stops the program (non-zero exit) instead of being printed and passed over.
  add_compile_options(-fsanitize=${shipfit_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${shipfit_sanitizers})
  # Eigen switches to its own aligned malloc (a pointer offset stored before the block) when it sees
  # AddressSanitizer, but the system Ceres was built without it and relies on glibc's 16-byte
  # aligned malloc: memory one side allocates and the other frees (BDCSVD under Ceres's covariance)
  # is then reported as a bad free. Match the system Ceres.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # Code that must know (a test's wall-clock bound means nothing at the sanitizers' 2-10x slowdown).
  add_compile_definitions(SHIPFIT_SANITIZED=1)
endif()

if(SHIPFIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHIPFIT_FUZZ needs clang and libFuzzer (apt-get install clang libfuzzer-14-dev): "
                        "configure with CC=clang CXX=clang++, as scripts/fuzz.sh does")
  endif()
  # Coverage instrumentation everywhere; the fuzz targets add libFuzzer's main (-fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()
