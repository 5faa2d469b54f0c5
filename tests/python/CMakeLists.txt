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

# `pip install .` into a clean venv and into the system Python's user site, then `import gouge`
# from outside the tree (pip_install_check.py). The backend reuses this build's CMake folder
# (GOUGE_BUILD_DIR): only the packing and the installs are timed here, not a compile.
add_test(NAME python_pip_install
         COMMAND ${GOUGE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(python_pip_install PROPERTIES LABELS "python" TIMEOUT 600
  ENVIRONMENT "GOUGE_BUILD_DIR=${PROJECT_BINARY_DIR};GOUGE_BUILD_JOBS=1;GOUGE_PYTHON=${GOUGE_PYTHON}")

# examples/first_hour.ipynb executed in a Jupyter kernel (nbclient + ipykernel), as a user runs it.
add_test(NAME python_notebook_first_hour
         COMMAND ${GOUGE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/notebook_check.py
                 ${PROJECT_SOURCE_DIR}/examples/first_hour.ipynb ${PROJECT_SOURCE_DIR})
set_tests_properties(python_notebook_first_hour PROPERTIES LABELS "python" TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
