cmake_minimum_required(VERSION 3.20)
project(gouge VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# No -ffast-math: results must be the same bits for any thread count and across restarts.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)

option(GOUGE_BUILD_TESTS "Build the tests" ON)
option(GOUGE_BUILD_BENCH "Build the benchmarks" ON)
# One run across ranks (mpirun -np N gouge run): on when Open MPI's development files are there
# (scripts/install-deps.sh installs them); without them gouge runs on one rank.
find_package(MPI COMPONENTS C QUIET)
option(GOUGE_WITH_MPI "Build the MPI domain decomposition" ${MPI_C_FOUND})
# The Python package (python/gouge + the pybind11 module _gouge) is built into build/python
# when Debian's pybind11-dev is there; GOUGE_PYTHON is the interpreter it is built for and the
# one `gouge figures` runs (Debian's, with numpy/pandas/matplotlib from Debian packages).
set(GOUGE_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the gouge package")
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${GOUGE_PYTHON})
find_package(pybind11 CONFIG QUIET)
option(GOUGE_BUILD_PYTHON "Build the Python package (needs pybind11-dev)" ${pybind11_FOUND})

find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)  # (core/crc32: the checksums of the files gouge writes)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# One library per pipeline stage; the analysis links only core and io, never the engine (the
# engine links the analysis: the in-run series).
function(gouge_library name folder)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
  add_library(${name} STATIC ${srcs})
  # Position-independent so that the Python module (a shared object) can link them too.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

gouge_library(gouge_core core fmt::fmt OpenMP::OpenMP_CXX ZLIB::ZLIB)
gouge_library(gouge_io io gouge_core hdf5::hdf5 nlohmann_json::nlohmann_json PkgConfig::TOMLPP)
target_include_directories(gouge_io PUBLIC ${HDF5_INCLUDE_DIRS})
gouge_library(gouge_analysis analysis gouge_core gouge_io Eigen3::Eigen)
gouge_library(gouge_physics physics gouge_core)
gouge_library(gouge_model model gouge_core gouge_io gouge_physics)
gouge_library(gouge_engine engine gouge_model gouge_physics gouge_io gouge_analysis)
# FP exceptions are never trapped: lets GCC turn the engine's branches on doubles into selects
# and vectorise those loops (the same values; no reassociation).
target_compile_options(gouge_engine PRIVATE -fno-trapping-math)
# The pair kernel: one source per instruction set, the best the CPU runs chosen at run time
# (engine/lane_kernels.h). No fused multiply-add in any of them: every one gives the same bits
# (no errno from sqrt: the constants of the law are hoisted out of the loop).
set(lane_kernels ${CMAKE_CURRENT_SOURCE_DIR}/src/engine/lane_kernels)
set_source_files_properties(${lane_kernels}_scalar.cpp ${lane_kernels}_portable.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${lane_kernels}_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off;-fno-math-errno")
  # (-Wno-*uninitialized: GCC 12's _mm512_sqrt_pd trips its own warning, GCC bug 105593)
  set_source_files_properties(${lane_kernels}_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mavx2;-mfma;-ffp-contract=off;-fno-math-errno;-Wno-uninitialized;-Wno-maybe-uninitialized")
  target_compile_definitions(gouge_engine PRIVATE GOUGE_LANE_KERNELS_X86=1)
else()
  set_source_files_properties(${lane_kernels}_avx2.cpp ${lane_kernels}_avx512.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
if(GOUGE_WITH_MPI)
  if(NOT MPI_C_FOUND)
    message(FATAL_ERROR "GOUGE_WITH_MPI is ON but no MPI was found: apt-get install libopenmpi-dev")
  endif()
  target_link_libraries(gouge_engine PUBLIC MPI::MPI_C)
  target_compile_definitions(gouge_engine PUBLIC GOUGE_WITH_MPI)
endif()
gouge_library(gouge_report report gouge_analysis gouge_io)
gouge_library(gouge_bench bench gouge_engine)
# The report page template is built from web/ by npm at configure time when available.
target_compile_definitions(gouge_report PRIVATE GOUGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
include(web/report_template.cmake)

# Campaigns: many runs as child processes, the paper's tables across them, a page.
gouge_library(gouge_campaign campaign gouge_engine gouge_analysis gouge_report)
include(web/campaign_template.cmake)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(gouge ${cli_srcs})
target_link_libraries(gouge PRIVATE gouge_engine gouge_analysis gouge_report gouge_campaign gouge_bench CLI11::CLI11)
# Where the source tree is: `gouge bench` finds the peers' decks in bench/peers.
target_compile_definitions(gouge PRIVATE GOUGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# `gouge figures` runs this interpreter with the package of build/python.
target_compile_definitions(gouge PRIVATE GOUGE_PYTHON="${GOUGE_PYTHON}")

if(GOUGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GOUGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
