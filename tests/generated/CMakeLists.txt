# The generated scene families (bench/scenes/generated): one tight instance (seed 3, margin
# 3 mm) of each family is reproducible and its witness passes `fprm validate`.
foreach(family slot box pipes openings clutter cavity)
  add_test(NAME fprm_generated_witness_${family}
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:fprm_generate_scenes>
            -DFPRM=$<TARGET_FILE:fprm> -DFAMILY=${family} -DSEED=3
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${family}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_witness.cmake)
endforeach()

fprm_add_test_suite(fprm_generated_tests
  SOURCES voxel_cavity_test.cpp
  LIBS fprm_meshgen)
