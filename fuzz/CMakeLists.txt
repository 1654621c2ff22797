# libFuzzer targets (preset `fuzz`, build-fuzz/; scripts/fuzz.sh). Configured instead of the
# normal build when FRESHFLOW_FUZZ is on: only the sources a target needs are compiled, with
# clang's -fsanitize=fuzzer,address,undefined, so the gcc build and its tests stay untouched.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FRESHFLOW_FUZZ needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
# toml++ header-only, so that the TOML parser itself is instrumented and its branches guide the
# fuzzer (the Debian package's compiled library would be a black box to it).
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)

set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer -g)
# Library defects the sanitizers would report on every input (each explained in the file).
set(FUZZ_COMPILE_FLAGS -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignorelist.txt)

# The case reader: `freshflow run`'s parse and validation, nothing that builds or runs a case.
# It reads through the geometry and law registries, so it takes every layer up to config/
# (each kind's folder also holds its builder and probes) but no solver, linear algebra or driver.
set(FUZZ_SOURCE_LAYERS core io models mixture aggregate pumping analysis cases config)
set(FUZZ_SOURCES)
foreach(layer ${FUZZ_SOURCE_LAYERS})
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  list(APPEND FUZZ_SOURCES ${layer_sources})
endforeach()
# The WCSPH applicability probe is attached by the driver only; it needs solvers/sph.
list(FILTER FUZZ_SOURCES EXCLUDE REGEX "analysis/applicability_probe.cpp$")
# The geometries that place coarse aggregate fill the rigid-body table (solvers/, shared).
list(APPEND FUZZ_SOURCES ${PROJECT_SOURCE_DIR}/src/solvers/rigid_clusters.cpp)
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(case_reader_fuzz case_reader_fuzz.cpp ${FUZZ_SOURCES})
target_include_directories(case_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src ${TOMLPP_INCLUDE_DIR})
target_compile_definitions(case_reader_fuzz PRIVATE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=1)
target_compile_options(case_reader_fuzz PRIVATE -Wall -Wextra ${FUZZ_FLAGS} ${FUZZ_COMPILE_FLAGS}
                       -include ${CMAKE_CURRENT_SOURCE_DIR}/toml_assert.hpp)
target_link_options(case_reader_fuzz PRIVATE ${FUZZ_FLAGS})
target_link_libraries(case_reader_fuzz PRIVATE Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)

# `ctest --test-dir build-fuzz -L fuzz`: the fuzzer for FRESHFLOW_FUZZ_SECONDS (default 60) from
# the seed corpus; any finding fails it. Only this tree has it: the default run never sees it.
set(FRESHFLOW_FUZZ_SECONDS 60 CACHE STRING "How long the ctest fuzz run lasts (s)")
add_test(NAME fuzz.case_reader
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:case_reader_fuzz>
                 ${FRESHFLOW_FUZZ_SECONDS})
math(EXPR FUZZ_TIMEOUT "${FRESHFLOW_FUZZ_SECONDS} + 600")  # + loading the corpus, margin
set_tests_properties(fuzz.case_reader PROPERTIES LABELS fuzz TIMEOUT ${FUZZ_TIMEOUT})
