# The Python package: python/gouge/*.py copied to build/python/gouge/ beside the compiled
# module _gouge (src/python/*.cpp), so that PYTHONPATH=build/python makes `import gouge` work
# (docs/python.md). The module links the same libraries as the gouge command.
set(GOUGE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/gouge)
file(GLOB binding_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
# The foreign-input options are those of `gouge convert` and `gouge analyze --format`, so that
# gouge.read() reads the same files the same way and says the same when they are wrong.
# NO_EXTRAS: no link-time optimisation (a minute of linking the static libraries again) and no strip.
pybind11_add_module(_gouge NO_EXTRAS ${binding_srcs} ${PROJECT_SOURCE_DIR}/src/cli/foreign_input_options.cpp)
target_link_libraries(_gouge PRIVATE gouge_engine gouge_analysis gouge_io CLI11::CLI11)
# gouge.__version__: the project's version, one number for the command, the package and pip.
target_compile_definitions(_gouge PRIVATE GOUGE_VERSION="${PROJECT_VERSION}")
set_target_properties(_gouge PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GOUGE_PYTHON_PACKAGE_DIR})

# (gouge/run.py became gouge/_run.py: a copy left from an older build is removed.)
file(REMOVE ${GOUGE_PYTHON_PACKAGE_DIR}/run.py)
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gouge/*.py)
set(copied)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${GOUGE_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${GOUGE_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} COMMENT "python/gouge/${name}")
  list(APPEND copied ${GOUGE_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(gouge_python_package ALL DEPENDS ${copied} _gouge)
