# cmake -DGENERATOR=... -DFPRM=... -DFAMILY=... -DSEED=... -DOUTPUT=<scratch dir> -P check_witness.cmake
# Generates one instance of a scene family twice (the bytes must agree: reproducible from the
# seed) and checks its witness path with `fprm validate` (it must be valid, exit 0).
file(REMOVE_RECURSE ${OUTPUT})
foreach(copy a b)
  execute_process(COMMAND ${GENERATOR} ${FAMILY} ${SEED} ${OUTPUT}/${copy}
                  RESULT_VARIABLE status OUTPUT_VARIABLE said ERROR_VARIABLE complaint)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "fprm_generate_scenes ${FAMILY} ${SEED} failed (${status}): ${complaint}")
  endif()
endforeach()
file(GLOB written RELATIVE ${OUTPUT}/a ${OUTPUT}/a/*)
foreach(file ${written})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUTPUT}/a/${file} ${OUTPUT}/b/${file}
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${FAMILY} ${SEED}: ${file} differs between two runs")
  endif()
endforeach()
execute_process(COMMAND ${FPRM} validate ${OUTPUT}/a/scene.json ${OUTPUT}/a/witness.json
                RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE complaint)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${FAMILY} ${SEED}: the witness is not valid (${status}):\n${report}${complaint}")
endif()
message(STATUS "${said}${report}")
