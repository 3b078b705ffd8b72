# libFuzzer over scene parsing + validation: any bytes in, never a crash, a hang or UB.
# Build with the `fuzz` preset (clang); run:  build/fuzz/tests/fuzz/scene_fuzz -max_total_time=60 CORPUS
add_executable(scene_fuzz scene_fuzz.cpp)
target_link_libraries(scene_fuzz PRIVATE landslide_scenefile landslide_warnings)
target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
