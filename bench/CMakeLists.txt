find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gouge_engine gouge_analysis benchmark::benchmark)
endforeach()
# The bond kernel inlined here is compiled as the engine compiles it (bonds.cpp: -fno-trapping-math).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bench_bonds.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
