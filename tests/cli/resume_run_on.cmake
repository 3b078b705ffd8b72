# landslide-solve --resume under a later end time and another snapshot interval runs on from
# the checkpoint; an end time before the checkpoint, or any other change, exits 2 and says why.
set(common ${SCENE} --quiet --set resolution.dx=0.008 --set run.output_interval=0)
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${SOLVE} ${common} --out ${DIR}/first.h5 --set run.end_time=0.02
                        --set run.checkpoint_interval=0.01
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${DIR}/first.h5.checkpoint.h5)
  message(FATAL_ERROR "the first run: exit ${rc}, no checkpoint? ${err}")
endif()
set(ckpt ${DIR}/first.h5.checkpoint.h5)
execute_process(COMMAND ${SOLVE} ${common} --out ${DIR}/on.h5 --set run.end_time=0.04
                        --set run.output_interval=0.01 --resume ${ckpt}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "completed, t = 0.04" OR NOT EXISTS ${DIR}/on.h5.snapshots/snap_00003.h5)
  message(FATAL_ERROR "running on to 0.04 s: exit ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${SOLVE} ${common} --out ${DIR}/early.h5 --set run.end_time=0.01 --resume ${ckpt}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "run.end_time \\(0.01 s\\) is not after the checkpoint")
  message(FATAL_ERROR "an end time before the checkpoint: exit ${rc}: ${err}")
endif()
execute_process(COMMAND ${SOLVE} ${common} --out ${DIR}/other.h5 --set run.end_time=0.04 --set numerics.cfl=0.15
                        --resume ${ckpt}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "different scenario \\(only run.end_time")
  message(FATAL_ERROR "another CFL number: exit ${rc}: ${err}")
endif()
file(REMOVE_RECURSE ${DIR})
