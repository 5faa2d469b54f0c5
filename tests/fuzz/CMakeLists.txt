# Fuzz targets (libFuzzer, clang-14) for every reader of other codes' files, gouge's own
# timeseries.csv and diameter files, and the configuration parser. A project of its own, built
# by tests/fuzz/run_fuzz.sh with clang++-14: it compiles gouge's core and io sources with
# coverage instrumentation and AddressSanitizer, so that the fuzzer sees into the readers.
cmake_minimum_required(VERSION 3.20)
project(gouge_fuzz C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++-14")
endif()
get_filename_component(GOUGE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
file(GLOB_RECURSE srcs ${GOUGE_ROOT}/src/core/*.cpp ${GOUGE_ROOT}/src/io/*.cpp)
add_library(gouge_fuzz_io STATIC ${srcs})
target_include_directories(gouge_fuzz_io PUBLIC ${GOUGE_ROOT}/src ${HDF5_INCLUDE_DIRS})
target_compile_options(gouge_fuzz_io PUBLIC ${sanitize} -fsanitize=fuzzer-no-link -Wno-unknown-pragmas)
target_link_options(gouge_fuzz_io PUBLIC ${sanitize})
target_link_libraries(gouge_fuzz_io PUBLIC hdf5::hdf5 ZLIB::ZLIB fmt::fmt nlohmann_json::nlohmann_json PkgConfig::TOMLPP)

foreach(target config liggghts lammps esys mercury csv timeseries plate_forces)
  add_executable(fuzz_${target} fuzz_target.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE GOUGE_FUZZ_${target})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE gouge_fuzz_io)
endforeach()
