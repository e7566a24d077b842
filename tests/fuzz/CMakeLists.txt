# libFuzzer targets (docs/reliability.md, "Fuzzing"): one executable per entry of fuzz_targets.h. Only with
# clang and -DLAMPA_FUZZ=ON, which also builds the engine with coverage and ASan + UBSan (top CMakeLists.txt).
foreach(target gltf png state extension trace)
  add_executable(fuzz_${target} fuzz_entry.cpp fuzz_targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE LAMPA_FUZZ_TARGET="${target}"
                             LAMPA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/engine)
  target_link_libraries(fuzz_${target} PRIVATE lampa_core lampa_trace)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
