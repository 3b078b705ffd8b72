# Service tests: pytest against a real landslided (Debian's python3, never a pyenv shim).
add_test(NAME python.service
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.service PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LANDSLIDED=$<TARGET_FILE:landslided>;LANDSLIDE_CLI=$<TARGET_FILE:landslide>;LANDSLIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 1200
  # Debian's gRPC is not built with -fsanitize=thread: under the tsan preset its inlined header
  # code races against its own (invisible) locks. TSan covers our concurrency in unit tests.
  LABELS uninstrumented-grpc)
