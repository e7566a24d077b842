find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary with every tests/*.cpp but test_mesa_math.cpp, which calls GL itself and so links libOSMesa:
# it is a binary of its own (lampa_mesa_tests), so that the ~540 test processes of the first do not each run
# LLVM's start-up (18 ms; lampa opens libOSMesa at run time, tools/reference/osmesa_library.h).
file(GLOB LAMPA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LAMPA_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_mesa_math.cpp)
add_executable(lampa_tests ${LAMPA_TEST_SOURCES})
target_include_directories(lampa_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(lampa_tests PRIVATE lampa_viewer lampa_explain lampa_vk lampa_reference lampa_compare
                      GTest::gtest_main)
add_executable(lampa_mesa_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_mesa_math.cpp)
target_include_directories(lampa_mesa_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(lampa_mesa_tests PRIVATE lampa_reference PkgConfig::OSMESA GTest::gtest_main)
# The build's paths, for test_paths.cpp alone (tests/test_paths.h: the other test files then hash the same in
# every clone, and ccache finds them).
set(LAMPA_TEST_PATHS
  LAMPA_PATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LAMPA_PATH_BINARY="$<TARGET_FILE:lampa>"
  LAMPA_PATH_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
add_dependencies(lampa_tests lampa)

# Tests run on lavapipe with the Khronos validation layer on; any validation message fails a test
# (engine/vk/context.cpp counts them, the tests check the count, and lampa exits 3 on one). The library
# reads no environment: tests/test_vulkan.h reads LAMPA_VALIDATION for the tests' in-process contexts,
# tools/lampa/env_switches.cpp for the CLI's (tests/test_env_switches.cpp). lavapipe's manifest is the one
# for this machine's architecture (lvp_icd.<uname -m>.json), else the only lvp_icd.*.json installed, as
# tools/lampa/main.cpp (lavapipeManifest) picks it.
set(LAMPA_LVP_ICD "/usr/share/vulkan/icd.d/lvp_icd.${CMAKE_HOST_SYSTEM_PROCESSOR}.json")
if(NOT EXISTS "${LAMPA_LVP_ICD}")
  file(GLOB LAMPA_LVP_ICDS /usr/share/vulkan/icd.d/lvp_icd.*.json)
  list(LENGTH LAMPA_LVP_ICDS LAMPA_LVP_ICD_COUNT)
  if(LAMPA_LVP_ICD_COUNT EQUAL 1)
    set(LAMPA_LVP_ICD "${LAMPA_LVP_ICDS}")
  else()
    message(WARNING "tests: no single lavapipe ICD manifest in /usr/share/vulkan/icd.d (found: ${LAMPA_LVP_ICDS}); "
                    "the tests run on the Vulkan loader's default driver")
    set(LAMPA_LVP_ICD "")
  endif()
endif()
set(LAMPA_TEST_ENV "LAMPA_VALIDATION=1" "GALLIUM_DRIVER=llvmpipe")
if(LAMPA_LVP_ICD)
  list(APPEND LAMPA_TEST_ENV "VK_ICD_FILENAMES=${LAMPA_LVP_ICD}")
endif()
# TIMEOUT: a test that hangs fails by name after 10 minutes (the slowest, under ASan, takes about 4) instead
# of holding the whole run until CI's limit.
# Labels: `ctest -L fast` is the quick loop (59.5 s with -j2 on 2 cores, measured: every unit, loader, agreement, CLI
# and refusal test), `ctest -L slow` the rest (captures of GL programs, export-gl builds, the viewer, the corpus
# and mutation sweeps); every test has one of the two, and plain `ctest` runs both (docs/performance.md).
set(LAMPA_SLOW_SUITES TracePrograms ViewerSoak ViewerCli ExportGl ExportGlCorpus ExportGlTraceLoop CorpusCli
    CorpusAgreement HostileGenerator Explain TraceImport TraceCompare TraceCapture TracePorting DocBlocks)
list(TRANSFORM LAMPA_SLOW_SUITES REPLACE "(.+)" "*\\1.*")
list(JOIN LAMPA_SLOW_SUITES ":" LAMPA_SLOW_FILTER)
gtest_discover_tests(lampa_tests
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  TEST_FILTER "-${LAMPA_SLOW_FILTER}" TEST_LIST lampa_fast_tests
  PROPERTIES ENVIRONMENT "${LAMPA_TEST_ENV}" TIMEOUT 600 LABELS fast
  DISCOVERY_TIMEOUT 60)
gtest_discover_tests(lampa_tests
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  TEST_FILTER "${LAMPA_SLOW_FILTER}" TEST_LIST lampa_slow_tests
  PROPERTIES ENVIRONMENT "${LAMPA_TEST_ENV}" TIMEOUT 600 LABELS slow
  DISCOVERY_TIMEOUT 60)
gtest_discover_tests(lampa_mesa_tests
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  PROPERTIES ENVIRONMENT "${LAMPA_TEST_ENV}" TIMEOUT 600 LABELS fast
  DISCOVERY_TIMEOUT 60)

# The scripts .ci/run and the README start run under bash (tests/scripts/check_shells.sh).
add_test(NAME scripts_run_under_bash COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/check_shells.sh)
set_tests_properties(scripts_run_under_bash PROPERTIES LABELS fast TIMEOUT 60)

# Scene generator consistency, generator unit checks, Khronos glTF-Validator over scenes/.
add_subdirectory(scenes)

# GL 1.x programs that the trace tests capture with apitrace at test time (tests/trace_programs/).
find_package(OpenGL COMPONENTS OpenGL GLX)
find_package(X11)
if(OpenGL_GLX_FOUND AND X11_FOUND)
  # The programs stand for a user's GL program: never sanitized (apitrace preloads its wrapper, and ASan
  # refuses to start unless its runtime comes first; LAMPA_SANITIZE builds lampa and the tests only).
  set(LAMPA_UNSANITIZED $<$<BOOL:${LAMPA_SANITIZE}>:-fno-sanitize=all>)
  add_executable(trace_values trace_programs/trace_values.c)
  target_link_libraries(trace_values PRIVATE OpenGL::GL OpenGL::GLX X11::X11)
  target_compile_options(trace_values PRIVATE ${LAMPA_UNSANITIZED})
  target_link_options(trace_values PRIVATE ${LAMPA_UNSANITIZED})
  add_dependencies(lampa_tests trace_values)
  list(APPEND LAMPA_TEST_PATHS LAMPA_PATH_TRACE_VALUES_PROGRAM="$<TARGET_FILE:trace_values>")
  # One program per group of GL 1.x calls (docs/trace-import.md), all in the directory of trace_values.
  foreach(program trace_primitives trace_lists trace_matrices trace_materials trace_vertex_forms
                  trace_lights_between trace_arrays trace_fragment trace_lines trace_fog trace_texgen trace_texenv trace_clip trace_pixels
                  trace_partial)
    add_executable(${program} trace_programs/${program}.c)
    target_link_libraries(${program} PRIVATE OpenGL::GL OpenGL::GLX X11::X11 m)
    target_compile_options(${program} PRIVATE ${LAMPA_UNSANITIZED})
    target_link_options(${program} PRIVATE ${LAMPA_UNSANITIZED})
    add_dependencies(lampa_tests ${program})
  endforeach()
  # An EGL window (glretrace keeps its back buffer across a swap, where a GLX window's is black).
  find_package(OpenGL COMPONENTS EGL)
  if(OpenGL_EGL_FOUND)
    add_executable(trace_egl_trails trace_programs/trace_egl_trails.c)
    target_link_libraries(trace_egl_trails PRIVATE OpenGL::EGL OpenGL::GL X11::X11)
    target_compile_options(trace_egl_trails PRIVATE ${LAMPA_UNSANITIZED})
    target_link_options(trace_egl_trails PRIVATE ${LAMPA_UNSANITIZED})
    add_dependencies(lampa_tests trace_egl_trails)
    target_compile_definitions(lampa_tests PRIVATE LAMPA_TRACE_EGL_PROGRAM=1)
  endif()
  # Textures: gluBuild2DMipmaps needs GLU (its levels reach the trace as glTexImage2D per level).
  if(TARGET OpenGL::GLU)
    add_executable(trace_textures trace_programs/trace_textures.c)
    target_link_libraries(trace_textures PRIVATE OpenGL::GLU OpenGL::GL OpenGL::GLX X11::X11)
    target_compile_options(trace_textures PRIVATE ${LAMPA_UNSANITIZED})
    target_link_options(trace_textures PRIVATE ${LAMPA_UNSANITIZED})
    add_dependencies(lampa_tests trace_textures)
    target_compile_definitions(lampa_tests PRIVATE LAMPA_TRACE_TEXTURES_PROGRAM=1)
  endif()
  list(APPEND LAMPA_TEST_PATHS LAMPA_PATH_TRACE_PROGRAM_DIR="$<TARGET_FILE_DIR:trace_values>")
  target_compile_definitions(lampa_tests PRIVATE LAMPA_HAVE_TRACE_PROGRAMS=1)
else()
  list(APPEND LAMPA_TEST_PATHS LAMPA_PATH_TRACE_PROGRAM_DIR="" LAMPA_PATH_TRACE_VALUES_PROGRAM="")
  message(STATUS "trace tests: libGL/GLX or X11 development files missing; the capture tests will skip")
endif()
target_link_libraries(lampa_tests PRIVATE lampa_trace lampa_gl_import)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp PROPERTIES COMPILE_DEFINITIONS "${LAMPA_TEST_PATHS}")

# The fuzz targets' entry functions, built into the test binary too: tests/test_fuzz_regressions.cpp replays
# every kept fuzz input (tests/fuzz/regressions/) through them; the trace mutator's model is tested there too
# (tests/test_trace_mutator.cpp).
target_sources(lampa_tests PRIVATE fuzz/fuzz_targets.cpp fuzz/trace_model.cpp fuzz/trace_mutator.cpp)
target_link_libraries(lampa_tests PRIVATE lampa_cli_common)

# libFuzzer executables (tests/fuzz): clang only, opt-in (top CMakeLists.txt, LAMPA_FUZZ).
if(LAMPA_FUZZ)
  add_subdirectory(fuzz)
endif()
