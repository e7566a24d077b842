# The libFuzzer target for the trace reader (fuzz_trace.cpp); only with clang and -DLAMPA_FUZZ=ON.
add_executable(fuzz_trace fuzz_trace.cpp)
target_compile_options(fuzz_trace PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_trace PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_trace PRIVATE lampa_trace)
target_include_directories(fuzz_trace PRIVATE ${PROJECT_SOURCE_DIR}/engine)
# Coverage feedback and sanitizers inside the reader itself.
target_compile_options(lampa_trace PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
