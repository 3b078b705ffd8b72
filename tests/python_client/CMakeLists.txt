# Python client tests: landslide_client against a real landslided (Debian's python3, never a
# pyenv shim). The client package comes from the source tree, the generated stubs from the build.
add_test(NAME python.client
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.client PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/client/python;LANDSLIDED=$<TARGET_FILE:landslided>;LANDSLIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=PASSIVE"
  TIMEOUT 1200
  # Debian's gRPC is not built with -fsanitize=thread (see tests/service/CMakeLists.txt).
  LABELS uninstrumented-grpc)
