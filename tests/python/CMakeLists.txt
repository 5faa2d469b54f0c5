# The Python package (python/gouge, docs/python.md) under pytest, one CTest test per file, with
# the package of this build on the path. Each file checks the package against the gouge
# command, hand-computed answers or independent reads of the files (csv, h5py, json).
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${GOUGE_PYTHON} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python_${name} PROPERTIES LABELS "python" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;GOUGE_BINARY=$<TARGET_FILE:gouge>;GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
