# Runs `frate run --compat 1981` on a deck and scores the listing with the
# manual's frate-compare. Fails when fewer than MIN_AGREE values agree.
execute_process(COMMAND ${FRATE} run --compat 1981 --program ${PROGRAM} ${DECK}
  OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "frate run exited ${rc}")
endif()
execute_process(COMMAND python3 ${COMPARE} ${OUT} --program ${PROGRAM} --quiet
  OUTPUT_VARIABLE cmp RESULT_VARIABLE crc)
message("${cmp}")
string(REGEX MATCH "([0-9]+) of ([0-9]+) values agree" m "${cmp}")
if(NOT m)
  message(FATAL_ERROR "frate-compare printed no summary")
endif()
if(CMAKE_MATCH_1 LESS MIN_AGREE)
  message(FATAL_ERROR "only ${CMAKE_MATCH_1} of ${CMAKE_MATCH_2} agree; at least ${MIN_AGREE} required")
endif()
