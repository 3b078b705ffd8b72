# --json prints a ValidationReport; --set overrides a field before validation.
execute_process(COMMAND ${SOLVE} --validate ${SCENE} --json --set resolution.dx=0.004
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit 0, got ${rc}: ${out}")
endif()
string(JSON valid GET "${out}" valid)
string(JSON dx GET "${out}" estimate dx)
if(NOT valid OR NOT dx MATCHES "^0\\.00400*1?$")
  message(FATAL_ERROR "override not applied or report invalid: ${out}")
endif()
execute_process(COMMAND ${SOLVE} --validate ${SCENE} --json --set run.end_time=-1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(JSON path GET "${out}" issues 0 field_path)
if(NOT rc EQUAL 2 OR NOT path STREQUAL "run.end_time")
  message(FATAL_ERROR "expected run.end_time to be rejected (rc ${rc}): ${out}")
endif()
