# cmake -DGENERATOR=... -DCOMPARER=... -DCOMMITTED=<repo>/meshes -DOUTPUT=<scratch dir>
#       -P compare_generated.cmake
# Runs the generator into OUTPUT and fails unless it writes the committed files of each assembly
# directory, the same text with the same numbers but for their last digits (COMPARER,
# compare_generated.cpp): catches hand edits and forgotten scripts/generate-meshes, while builds
# for other instruction sets round the last digits differently.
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
    execute_process(COMMAND ${COMPARER} ${OUTPUT}/${file} ${COMMITTED}/${file}
                    RESULT_VARIABLE differ)
    if(differ)
      list(APPEND stale ${file})
    endif()
  endforeach()
endforeach()
if(stale)
  list(REMOVE_DUPLICATES stale)
  message(FATAL_ERROR "meshes/ differs from the generator's output; run scripts/generate-meshes: ${stale}")
endif()
