cmake_minimum_required(VERSION 3.25)
project(freshflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FRESHFLOW_BUILD_TESTS "Build the test suite" ON)
option(FRESHFLOW_BUILD_BENCH "Build the benchmarks" ON)
option(FRESHFLOW_FUZZ "Build only the libFuzzer targets under fuzz/ (clang; preset fuzz)" OFF)

if(FRESHFLOW_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# hypre (algebraic multigrid, linalg/amg_solver.hpp): Debian's build is an MPI one.
pkg_check_modules(MPI REQUIRED IMPORTED_TARGET mpi-c)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
add_library(hypre::hypre INTERFACE IMPORTED)
target_include_directories(hypre::hypre INTERFACE ${HYPRE_INCLUDE_DIR})
target_link_libraries(hypre::hypre INTERFACE ${HYPRE_LIBRARY} PkgConfig::MPI)
# Only MPI's C interface is used; its deprecated C++ bindings would need libmpi_cxx.
target_compile_definitions(hypre::hypre INTERFACE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# CHOLMOD (SuiteSparse): the supernodal Cholesky of a large two-level coarse matrix
# (linalg/two_level.cpp), through Eigen's CholmodSupport.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(suitesparse::cholmod INTERFACE IMPORTED)
target_include_directories(suitesparse::cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(suitesparse::cholmod INTERFACE ${CHOLMOD_LIBRARY})

add_compile_options(-Wall -Wextra -Wpedantic)

# The library: every source under src/, one folder per architectural layer
# (core, models, solvers, linalg, cases, analysis, io, pumping, mixture).
file(GLOB_RECURSE FRESHFLOW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(freshflow_lib STATIC ${FRESHFLOW_SOURCES})
target_include_directories(freshflow_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(freshflow_lib PUBLIC Eigen3::Eigen PkgConfig::TOMLPP fmt::fmt
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX hypre::hypre
                      suitesparse::cholmod)
target_compile_definitions(freshflow_lib PUBLIC FRESHFLOW_VERSION="${PROJECT_VERSION}")

# The files the report page carries (src/report/assets.hpp), built into the library as string
# constants: the vendored plotting library, the page's own script and style, reference data.
set(FRESHFLOW_ASSETS
    uplot_js=${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js
    uplot_css=${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.min.css
    uplot_license=${PROJECT_SOURCE_DIR}/third_party/uplot/LICENSE
    page_js=${PROJECT_SOURCE_DIR}/src/report/page/report.js
    page_css=${PROJECT_SOURCE_DIR}/src/report/page/report.css
    martin_moyce_csv=${PROJECT_SOURCE_DIR}/cases/reference/martin_moyce_1952.csv
    thesis_toml=${PROJECT_SOURCE_DIR}/data/thesis.toml)
set(asset_files "")
foreach(entry IN LISTS FRESHFLOW_ASSETS)
  string(REGEX REPLACE "^[^=]*=" "" file "${entry}")
  list(APPEND asset_files "${file}")
endforeach()
list(JOIN FRESHFLOW_ASSETS "|" asset_entries)
set(FRESHFLOW_ASSETS_SOURCE ${PROJECT_BINARY_DIR}/generated/report_assets.cpp)
add_custom_command(
  OUTPUT ${FRESHFLOW_ASSETS_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FRESHFLOW_ASSETS_SOURCE}
          -DNAMESPACE=freshflow::report::assets -DENTRIES=${asset_entries}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${asset_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the report page's files"
  VERBATIM)
target_sources(freshflow_lib PRIVATE ${FRESHFLOW_ASSETS_SOURCE})

# The program: the command line only.
file(GLOB FRESHFLOW_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
add_executable(freshflow ${FRESHFLOW_APP_SOURCES})
target_link_libraries(freshflow PRIVATE freshflow_lib CLI11::CLI11)

if(FRESHFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRESHFLOW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
