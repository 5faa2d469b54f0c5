find_package(GTest REQUIRED)
include(GoogleTest)
# Real ESyS-Particle 2.3.5 output (a slab of a sheared cell, tests/data/readers/esys_real),
# unpacked into the build tree for the reader tests; again whenever the archive changes.
set(GOUGE_ESYS_REAL_ARCHIVE ${CMAKE_CURRENT_SOURCE_DIR}/data/readers/esys_real/om015_like_slab.tar.xz)
set(GOUGE_ESYS_REAL_DIR ${CMAKE_CURRENT_BINARY_DIR}/data/esys_real)
file(REMOVE_RECURSE ${GOUGE_ESYS_REAL_DIR})
file(ARCHIVE_EXTRACT INPUT ${GOUGE_ESYS_REAL_ARCHIVE} DESTINATION ${GOUGE_ESYS_REAL_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GOUGE_ESYS_REAL_ARCHIVE})
# One test executable per folder of tests/, named after it; every *.cpp in it is globbed.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir STREQUAL "fuzz")  # (fuzz: its own project, below)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    if(srcs)
      add_executable(test_${dir} ${srcs})
      target_link_libraries(test_${dir} PRIVATE gouge_engine gouge_analysis gouge_report gouge_campaign gouge_bench
                            GTest::gtest_main GTest::gmock)
      target_compile_definitions(test_${dir} PRIVATE
        GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GOUGE_BINARY="$<TARGET_FILE:gouge>"
        GOUGE_ESYS_REAL_DIR="${GOUGE_ESYS_REAL_DIR}")
      add_dependencies(test_${dir} gouge)
      gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
    endif()
  endif()
endforeach()
# The fuzz targets (libFuzzer, clang-14) of the readers and the configuration parser, built as a
# project of their own (tests/fuzz) and run for a fixed number of inputs each (~4 min on 2 cores).
add_test(NAME fuzz_readers_and_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 3000)
# (COST: started first, so that its clang build overlaps the other tests instead of ending the run)
set_tests_properties(fuzz_readers_and_config PROPERTIES LABELS "fuzz;readers" SKIP_RETURN_CODE 77 TIMEOUT 1200
  ENVIRONMENT "GOUGE_FUZZ_JOBS=1" COST 10000)
# The Python package's pytest files (tests/python), when the package is built.
if(GOUGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# Script tests (browser, VTK reader) register themselves from tests/scripts/CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/CMakeLists.txt)
  add_subdirectory(scripts)
endif()
