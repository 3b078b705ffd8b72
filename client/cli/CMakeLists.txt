add_executable(landslide
  main.cpp
  connection.cpp
  validate_command.cpp
  screen_command.cpp
  job_commands.cpp
  job_view.cpp
)
target_include_directories(landslide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landslide PRIVATE landslide_grpc landslide_scenefile OpenSSL::Crypto CLI11::CLI11 landslide_warnings)
