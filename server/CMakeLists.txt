# The daemon. api/ only translates and delegates: validation and screening live in the
# solver layer, jobs (issue 5) in jobs/, the SQLite store in store/.
find_package(spdlog REQUIRED CONFIG)

add_library(landslide_server_api STATIC
  api/landslide_service.cpp
  api/screen_request.cpp
)
target_include_directories(landslide_server_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landslide_server_api PUBLIC landslide_grpc landslide_scenefile spdlog::spdlog
                      PRIVATE landslide_warnings)

add_executable(landslided main.cpp)
target_link_libraries(landslided PRIVATE landslide_server_api gRPC::grpc++_reflection CLI11::CLI11 landslide_warnings)
