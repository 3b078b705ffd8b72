include(GoogleTest)

add_executable(landslide_unit_tests
  unit/bingham_fluid_test.cpp
  unit/cell_grid_test.cpp
  unit/neighbour_lists_test.cpp
  unit/water_interactions_test.cpp
  unit/soil_interactions_test.cpp
  unit/gauge_summary_test.cpp
  unit/geometry_test.cpp
  unit/heller_hager_test.cpp
  unit/particle_layout_test.cpp
  unit/particle_store_test.cpp
  unit/printable_test.cpp
  unit/prescribed_motion_test.cpp
  unit/result_reader_test.cpp
  unit/rigid_body_contact_test.cpp
  unit/scene_file_test.cpp
  unit/seepage_coupling_test.cpp
  unit/slide_material_test.cpp
  unit/soil_physics_test.cpp
  unit/soil_water_coupling_test.cpp
  unit/validation_cost_test.cpp
  unit/validation_test.cpp
  unit/water_physics_test.cpp
)
target_link_libraries(landslide_unit_tests PRIVATE landslide_scenefile GTest::gtest_main landslide_warnings)
target_compile_definitions(landslide_unit_tests PRIVATE LANDSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(landslide_unit_tests DISCOVERY_TIMEOUT 60)

# The tsan preset builds none of these: Debian's libgomp is not instrumented, so TSan cannot
# judge the OpenMP solver, and compiling them would only spend CI's time.
if(LANDSLIDE_SOLVER_TESTS)
  # Solver behaviour (checkpoints, determinism, guards, output, 3D) and the soil hard cases: short
  # runs that every preset's sanitizer also sees.
  add_executable(landslide_solver_tests
    validation/run_layer_test.cpp
    validation/scene_property_test.cpp
    validation/soil_hard_cases_test.cpp
    validation/solver_behaviour_test.cpp
  )
  # Physics validation (coarse): the CASES.md targets, minutes, not tens of minutes. Labelled
  # `validation`: the sanitizer presets leave them out (ASan makes them ten times slower, over CI's
  # budget) and instead run every bundled scene for a few steps (smoke.*, below).
  add_executable(landslide_validation_tests
    validation/bingham_validation_test.cpp
    validation/coupling_validation_test.cpp
    validation/rigid_slide_validation_test.cpp
    validation/seepage_validation_test.cpp
    validation/slide_studies_test.cpp
    validation/soil_validation_test.cpp
    validation/water_validation_test.cpp
  )
  foreach(target IN ITEMS landslide_solver_tests landslide_validation_tests)
    target_include_directories(${target} PRIVATE validation)
    target_link_libraries(${target} PRIVATE landslide_scenefile GTest::gtest_main landslide_warnings)
    target_compile_definitions(${target} PRIVATE LANDSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  # One thread per test unless a test asks for more, and passive OpenMP waits: ctest -j2 on two
  # cores must not oversubscribe spinning OpenMP teams.
  gtest_discover_tests(landslide_solver_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS solver TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  gtest_discover_tests(landslide_validation_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS validation TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

  # Every bundled scene, for a few dozen steps with a snapshot and a checkpoint on the way: what
  # the validation tests cover, at a cost the sanitizers can afford.
  set(smoke_scenes
    "column_collapse_bui2008 0.0004 0.0002"
    "dam_break_buchner 0.002 0.001"
    "dam_break_lobovsky 0.001 0.0005"
    "dam_break_martin_moyce 0.001 0.0005"
    "fast_slide_subaerial 0.0015 0.0007"
    "hydrostatic_tank 0.002 0.001"
    "slow_slide_submerged 0.0022 0.001"
    "solitary_wave 0.004 0.002")
  foreach(entry IN LISTS smoke_scenes)
    separate_arguments(entry)
    list(GET entry 0 stem)
    list(GET entry 1 end)
    list(GET entry 2 every)
    add_test(NAME smoke.${stem}
             COMMAND ${CMAKE_COMMAND} -DSOLVE=$<TARGET_FILE:landslide-solve>
                     -DSCENE=${PROJECT_SOURCE_DIR}/scenes/${stem}.yaml -DEND=${end} -DEVERY=${every}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke/${stem}.h5
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/smoke_run.cmake)
    set_tests_properties(smoke.${stem} PROPERTIES LABELS smoke TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  endforeach()
  # landslide-solve --resume running on to a later end time, and its refusals (it runs the solver).
  add_test(NAME cli.resume_run_on
           COMMAND ${CMAKE_COMMAND} -DSOLVE=$<TARGET_FILE:landslide-solve>
                   -DSCENE=${PROJECT_SOURCE_DIR}/scenes/dam_break_martin_moyce.yaml
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli_resume_run_on
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_run_on.cmake)
  set_tests_properties(cli.resume_run_on PROPERTIES LABELS smoke TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()

# The command-line contract of landslide-solve --validate: exit 0 and 2, field paths printed.
file(GLOB bundled_scenes ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
foreach(scene IN LISTS bundled_scenes)
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME cli.validate_bundled.${stem} COMMAND landslide-solve --validate ${scene})
endforeach()
file(GLOB invalid_scenes ${PROJECT_SOURCE_DIR}/tests/scenes/invalid/*.yaml)
foreach(scene IN LISTS invalid_scenes)
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME cli.reject_invalid.${stem}
           COMMAND ${CMAKE_COMMAND} -DSOLVE=$<TARGET_FILE:landslide-solve> -DSCENE=${scene}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_rejected.cmake)
endforeach()
add_test(NAME cli.validate_json_override
         COMMAND ${CMAKE_COMMAND} -DSOLVE=$<TARGET_FILE:landslide-solve>
                 -DSCENE=${PROJECT_SOURCE_DIR}/scenes/dam_break_martin_moyce.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/json_override.cmake)

if(LANDSLIDE_BUILD_SERVER)
  add_subdirectory(service)
  add_subdirectory(python_client)
endif()

# The scene reference is generated from the proto; a stale committed copy fails here.
add_test(NAME docs.scene_reference_up_to_date
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/docs/make_scene_reference.py --check)

if(LANDSLIDE_BUILD_SERVER)
  # The daemon's job store and job manager, without gRPC or the solver (TSan-clean).
  add_executable(landslide_server_tests
    server/job_store_test.cpp
    server/job_manager_test.cpp
    server/daemon_config_test.cpp
    server/job_runner_test.cpp
  )
  target_link_libraries(landslide_server_tests PRIVATE landslide_jobs GTest::gtest_main landslide_warnings)
  target_compile_definitions(landslide_server_tests PRIVATE LANDSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(landslide_server_tests DISCOVERY_TIMEOUT 60)
endif()
