# cmake -DGENERATOR=... -DCOMMITTED=<repo>/meshes -DOUTPUT=<scratch dir> -P compare_generated.cmake
# Runs the generator into OUTPUT and fails unless it writes exactly the committed files of each
# assembly directory, byte for byte (catches hand edits and forgotten scripts/generate-meshes).
file(REMOVE_RECURSE ${OUTPUT})
execute_process(COMMAND ${GENERATOR} ${OUTPUT} RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fprm_generate_meshes failed (${status})")
endif()
file(GLOB assemblies RELATIVE ${OUTPUT} ${OUTPUT}/*)
foreach(assembly ${assemblies})
  file(GLOB generated RELATIVE ${OUTPUT} ${OUTPUT}/${assembly}/*)
  file(GLOB committed RELATIVE ${COMMITTED} ${COMMITTED}/${assembly}/*.off
       ${COMMITTED}/${assembly}/scene.json)
  foreach(file ${generated} ${committed})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUTPUT}/${file}
                            ${COMMITTED}/${file} RESULT_VARIABLE differ)
    if(differ)
      list(APPEND stale ${file})
    endif()
  endforeach()
endforeach()
if(stale)
  list(REMOVE_DUPLICATES stale)
  message(FATAL_ERROR "meshes/ differs from the generator's output; run scripts/generate-meshes: ${stale}")
endif()
