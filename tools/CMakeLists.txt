# The reference renderer: the only code that speaks GL (OSMesa and EGL surfaceless).
file(GLOB LAMPA_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(lampa_reference STATIC ${LAMPA_REFERENCE_SOURCES})
target_include_directories(lampa_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# libOSMesa is opened at run time (reference/osmesa_library.h: linking it costs every process LLVM's start-up);
# only its header is used here.
target_include_directories(lampa_reference PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(lampa_reference PUBLIC lampa_core PkgConfig::EGL ${CMAKE_DL_LIBS})

# lampa export-gl (tools/export_gl): a scene as a C program making the reference's GL calls (as text; no GL).
file(GLOB LAMPA_EXPORT_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export_gl/*.cpp)
add_library(lampa_export_gl STATIC ${LAMPA_EXPORT_GL_SOURCES})
target_include_directories(lampa_export_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_export_gl PUBLIC lampa_core lampa_reference)

# The job layer (tools/job): scene + camera + state + size -> what a renderer draws. Core only, no Vulkan,
# no GL: render, reference, view and the compare suite share it.
file(GLOB LAMPA_JOB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/job/*.cpp)
add_library(lampa_job STATIC ${LAMPA_JOB_SOURCES})
target_include_directories(lampa_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_job PUBLIC lampa_core)
target_compile_definitions(lampa_job PRIVATE LAMPA_VERSION="${PROJECT_VERSION}")

# Image and scene comparison; the scene suite (compare/scene_suite.h) drives both renderers.
file(GLOB LAMPA_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp)
add_library(lampa_compare STATIC ${LAMPA_COMPARE_SOURCES})
target_include_directories(lampa_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_compare PUBLIC lampa_core lampa_job lampa_vk lampa_reference lampa_gl_import)
target_compile_definitions(lampa_compare PRIVATE LAMPA_VERSION="${PROJECT_VERSION}")

# Explaining a pixel (tools/explain, `lampa explain`, the viewer's explain panel): derived renders on the
# Vulkan renderer plus the CPU's lighting breakdown (engine/scene/lighting_breakdown.h).
file(GLOB LAMPA_EXPLAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/explain/*.cpp)
add_library(lampa_explain STATIC ${LAMPA_EXPLAIN_SOURCES})
target_include_directories(lampa_explain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_explain PUBLIC lampa_core lampa_vk)

# The viewer (tools/viewer, `lampa view`) as a library the CLI and the tests link: GLFW window + Dear
# ImGui over vk::WindowTarget. Debian's libimgui-dev has no CMake config and its .pc link order fails, so
# the static library (which carries the GLFW and Vulkan backends) is wrapped here; stb provides the font
# rasteriser it calls.
find_package(glfw3 REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_library(LAMPA_IMGUI_LIBRARY NAMES libimgui.a imgui REQUIRED)
find_path(LAMPA_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(lampa_imgui STATIC IMPORTED)
set_target_properties(lampa_imgui PROPERTIES
  IMPORTED_LOCATION ${LAMPA_IMGUI_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES "${LAMPA_IMGUI_INCLUDE_DIR};${LAMPA_IMGUI_INCLUDE_DIR}/backends"
  INTERFACE_LINK_LIBRARIES "glfw;Vulkan::Vulkan;PkgConfig::STB")
file(GLOB LAMPA_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_library(lampa_viewer STATIC ${LAMPA_VIEWER_SOURCES})
target_include_directories(lampa_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_viewer PUBLIC lampa_vk lampa_job lampa_explain lampa_imgui glfw)
target_compile_definitions(lampa_viewer PRIVATE LAMPA_VERSION="${PROJECT_VERSION}")

# The CLI's argument helpers, LAMPA_MAX_* limits and views-file reader (tools/lampa): no device, no GL. A
# library of its own so that the views fuzz target and the tests (tests/fuzz) link the same code as lampa.
set(LAMPA_CLI_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lampa/cli_common.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lampa/load_limits_env.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lampa/views_file.cpp)
add_library(lampa_cli_common STATIC ${LAMPA_CLI_COMMON_SOURCES})
target_include_directories(lampa_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_cli_common PUBLIC lampa_job lampa_core CLI11::CLI11)

# The one executable: lampa render | reference | compare | view | trace-info | import-trace | export-gl | explain | bench.
file(GLOB LAMPA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lampa/*.cpp)
list(REMOVE_ITEM LAMPA_CLI_SOURCES ${LAMPA_CLI_COMMON_SOURCES})
add_executable(lampa ${LAMPA_CLI_SOURCES})
target_include_directories(lampa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa PRIVATE lampa_viewer lampa_explain lampa_vk lampa_reference lampa_export_gl lampa_compare lampa_job lampa_cli_common lampa_trace lampa_gl_import CLI11::CLI11)
target_compile_definitions(lampa PRIVATE LAMPA_VERSION="${PROJECT_VERSION}")
set_target_properties(lampa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# lampa --version names the commit: generated/lampa_commit.h, rewritten at each build when the commit changes.
add_custom_target(lampa_commit_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/lampa_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lampa/commit_header.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/lampa_commit.h
  COMMENT "lampa commit header")
add_dependencies(lampa lampa_commit_header)
target_include_directories(lampa PRIVATE ${CMAKE_BINARY_DIR}/generated)
