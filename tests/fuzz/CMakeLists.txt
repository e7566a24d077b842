# libFuzzer targets (docs/reliability.md, "Fuzzing"): one executable per entry of fuzz_targets.h. Only with
# clang and -DLAMPA_FUZZ=ON, which also builds the engine with coverage and ASan + UBSan (top CMakeLists.txt).
# The entry functions are compiled once, into a library every executable links: views needs the CLI's
# views-file reader (tools/lampa), shard the merge of `compare --merge` (tools/compare), trace the importer.
add_library(lampa_fuzz_targets STATIC fuzz_targets.cpp trace_model.cpp)
target_compile_definitions(lampa_fuzz_targets PRIVATE LAMPA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(lampa_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(lampa_fuzz_targets PUBLIC lampa_core lampa_trace lampa_gl_import lampa_cli_common lampa_compare)
foreach(target gltf png state extension trace views shard)
  add_executable(fuzz_${target} fuzz_entry.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE LAMPA_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE lampa_fuzz_targets)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The structure-aware mutator (trace_mutator.h) is the trace target's alone: libFuzzer uses a custom mutator
# for every input once one is linked in.
target_sources(fuzz_trace PRIVATE trace_mutator.cpp fuzz_trace_mutator.cpp)
