# Runs a study under `mpirun -n 2` and in one process, and requires the two
# study.csv files to be identical. Arguments: FRATE MPIEXEC DECK STUDY OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(
  COMMAND ${MPIEXEC} --allow-run-as-root --oversubscribe -n 2
          ${FRATE} sweep ${DECK} ${STUDY} --out ${OUT}/mpi --jobs 1 --no-progress
  RESULT_VARIABLE rc_mpi OUTPUT_VARIABLE out_mpi ERROR_VARIABLE err_mpi)
if(NOT rc_mpi EQUAL 0)
  message(FATAL_ERROR "mpirun -n 2 frate sweep failed (${rc_mpi}):\n${out_mpi}\n${err_mpi}")
endif()
execute_process(
  COMMAND ${FRATE} sweep ${DECK} ${STUDY} --out ${OUT}/single --jobs 2 --no-progress
  RESULT_VARIABLE rc_one OUTPUT_VARIABLE out_one ERROR_VARIABLE err_one)
if(NOT rc_one EQUAL 0)
  message(FATAL_ERROR "frate sweep failed (${rc_one}):\n${out_one}\n${err_one}")
endif()
file(READ ${OUT}/mpi/study.csv csv_mpi)
file(READ ${OUT}/single/study.csv csv_one)
if(NOT csv_mpi STREQUAL csv_one)
  message(FATAL_ERROR "study.csv differs between 2 ranks and 1 process:\n--- mpi\n${csv_mpi}\n--- single\n${csv_one}")
endif()
string(REGEX MATCHALL "\n" rows "${csv_one}")
list(LENGTH rows n)
message(STATUS "2 ranks and 1 process agree: ${n} lines of study.csv\n${err_mpi}")
