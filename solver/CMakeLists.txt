# The solver library: geometry, scene model and validation, particles and physics.
# Depends on Eigen, HDF5 and OpenMP only: never on protobuf, gRPC or SQLite.
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(landslide_solver STATIC
  geometry/polygon.cpp
  geometry/spatial_index.cpp
  io/hdf5.cpp
  io/result_reader.cpp
  io/run_files.cpp
  probes/probe_set.cpp
  run/loop.cpp
  run/run.cpp
  sim/initial_settling.cpp
  sim/setup.cpp
  sim/simulation.cpp
  screening/heller_hager.cpp
  scene/checker.cpp
  scene/estimate.cpp
  scene/particle_layout.cpp
  scene/still_water.cpp
  scene/validate.cpp
  scene/validate_geometry.cpp
  scene/validate_materials.cpp
)
target_include_directories(landslide_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The version the result files record (run/run.cpp), on that file only: a new version rebuilds one file.
set_source_files_properties(run/run.cpp PROPERTIES COMPILE_DEFINITIONS LANDSLIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(landslide_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX hdf5::hdf5 PRIVATE landslide_warnings)
# sqrt need not set errno (nothing reads it): otherwise each sqrt keeps a branch to the library
# call, which stops the pair loops from vectorising.
target_compile_options(landslide_solver PRIVATE -fno-math-errno)

# Scene files: YAML -> protobuf JSON mapping -> landslide.v1.Scenario -> scene::Scene.
# Protobuf (messages only) lives here, outside the solver proper; still no gRPC.
add_library(landslide_scenefile STATIC
  scenefile/yaml_json.cpp
  scenefile/printable.cpp
  scenefile/report_text.cpp
  scenefile/scene_file.cpp
  scenefile/translate.cpp
  scenefile/scenario_record.cpp
)
target_include_directories(landslide_scenefile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landslide_scenefile PUBLIC landslide_solver landslide_proto
                      PRIVATE yaml-cpp landslide_warnings)

add_executable(landslide-solve app/landslide_solve.cpp app/run_report.cpp)
target_link_libraries(landslide-solve PRIVATE landslide_scenefile CLI11::CLI11 landslide_warnings)
