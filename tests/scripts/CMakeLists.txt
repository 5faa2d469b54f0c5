# Script tests: the report page in headless chromium (node --test), on a synthetic run and end
# to end on a real one; the VTK files read back with VTK's own reader (/usr/bin/python3 with
# python3-vtk9); a snapshot written with h5py read by gouge. Exit code 77 means a tool is
# missing: CTest reports the test as skipped, with the reason in its output.
find_program(GOUGE_NODE node)
if(GOUGE_NODE)
  add_test(NAME report_page_in_chromium
           COMMAND ${GOUGE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report_page.test.mjs)
  set_tests_properties(report_page_in_chromium PROPERTIES LABELS "scripts;report" SKIP_RETURN_CODE 77
    TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
  add_test(NAME campaign_page_in_chromium
           COMMAND ${GOUGE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/campaign_page.test.mjs)
  set_tests_properties(campaign_page_in_chromium PROPERTIES LABELS "scripts;campaign" SKIP_RETURN_CODE 77
    TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
  # The section of breakable grains: hidden without bonds, drawn as written with them.
  add_test(NAME report_breakage_in_chromium
           COMMAND ${GOUGE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report_breakage.test.mjs)
  set_tests_properties(report_breakage_in_chromium PROPERTIES LABELS "scripts;report" SKIP_RETURN_CODE 77
    TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
  # gouge run, analyze and report on a 300-particle cell, then the page in chromium (~15 s).
  add_test(NAME report_end_to_end_in_chromium
           COMMAND ${GOUGE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report_end_to_end.test.mjs)
  set_tests_properties(report_end_to_end_in_chromium PROPERTIES LABELS "scripts;report;e2e" SKIP_RETURN_CODE 77
    TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
endif()
add_test(NAME vtk_files_read_by_vtk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_files_test.py)
set_tests_properties(vtk_files_read_by_vtk PROPERTIES LABELS "scripts;report" SKIP_RETURN_CODE 77
  TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
# A snapshot written by hand with h5py's defaults (UTF-8 variable-length string attributes),
# analysed by gouge: F_c and K+1 of a known chain.
add_test(NAME h5py_snapshot_analyzed
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/h5py_snapshot_test.py)
set_tests_properties(h5py_snapshot_analyzed PROPERTIES LABELS "scripts;interop" SKIP_RETURN_CODE 77
  TIMEOUT 120 ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>")
# docs/data/validation_tables.py (docs/validation.md's tables) on the quick campaign's files.
add_test(NAME validation_tables_script
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation_tables_test.py)
set_tests_properties(validation_tables_script PROPERTIES LABELS "scripts;campaign"
  TIMEOUT 300 ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
# gouge analyze on real ESyS-Particle output in its three formats against an independent
# computation from the raw files (numpy).
add_test(NAME esys_real_output_analyzed
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/esys_real_output_test.py)
set_tests_properties(esys_real_output_analyzed PROPERTIES LABELS "scripts;interop" SKIP_RETURN_CODE 77
  TIMEOUT 120 ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>;GOUGE_ESYS_REAL_DIR=${GOUGE_ESYS_REAL_DIR}")
# gouge campaign --scheduler slurm on a real one-node Slurm started (and stopped) by the test
# under a temporary folder: submission, scancel, the time-limit warning, --status,
# resubmission, --chain, and tables equal to the local mode's (~30 s). Skipped (77) only when
# Slurm is not installed; scripts/install-deps.sh installs it.
add_test(NAME slurm_campaign
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.py)
set_tests_properties(slurm_campaign PROPERTIES LABELS "scripts;campaign;slurm" SKIP_RETURN_CODE 77
  TIMEOUT 240 RUN_SERIAL TRUE ENVIRONMENT "GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GOUGE_BINARY=$<TARGET_FILE:gouge>")
# One run on 1, 2, 4 MPI ranks and resumed on another rank count: the same bits, a cell of
# breakable grains too (~60 s; 110 s on 2 busy cores).
add_test(NAME mpi_runs_agree_bit_for_bit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_test.sh)
set_tests_properties(mpi_runs_agree_bit_for_bit PROPERTIES LABELS "scripts;engine;mpi" SKIP_RETURN_CODE 77
  TIMEOUT 400 RUN_SERIAL TRUE ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>")
# gouge bench killed with SIGKILL: its gouge worker, and mpirun with a stand-in lmp on 2 ranks,
# end too (~10 s).
add_test(NAME bench_killed_leaves_no_workers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_kill_test.sh)
set_tests_properties(bench_killed_leaves_no_workers PROPERTIES LABELS "scripts;bench" SKIP_RETURN_CODE 77
  TIMEOUT 120 ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>;OMPI_MCA_btl_vader_backing_directory=/tmp")
# A full disk (a 3 MB tmpfs, where the test may mount one; and a write failure injected by
# GOUGE_FAIL_WRITE_AFTER_BYTES): a resumable stop with a message that says so, then the same
# bits after a resume (~15 s).
add_test(NAME disk_full_stops_resumably
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh)
set_tests_properties(disk_full_stops_resumably PROPERTIES LABELS "scripts;engine" SKIP_RETURN_CODE 77
  TIMEOUT 180 ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>")
# Two processes on one run folder: the second is refused naming the first's PID; after SIGKILL
# a resume takes the folder over (~5 s).
add_test(NAME run_folder_locked
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_lock_test.sh)
set_tests_properties(run_folder_locked PROPERTIES LABELS "scripts;engine;campaign" SKIP_RETURN_CODE 77
  TIMEOUT 120 ENVIRONMENT "GOUGE_BINARY=$<TARGET_FILE:gouge>")
