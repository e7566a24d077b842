# The reference renderer: the only code that speaks GL (OSMesa and EGL surfaceless).
file(GLOB LAMPA_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(lampa_reference STATIC ${LAMPA_REFERENCE_SOURCES})
target_include_directories(lampa_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_reference PUBLIC lampa_core PkgConfig::OSMESA PkgConfig::EGL)

# Image and scene comparison.
file(GLOB LAMPA_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp)
add_library(lampa_compare STATIC ${LAMPA_COMPARE_SOURCES})
target_include_directories(lampa_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_compare PUBLIC lampa_core)

# The one executable: lampa render | reference | compare | view.
file(GLOB LAMPA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lampa/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_executable(lampa ${LAMPA_CLI_SOURCES})
target_include_directories(lampa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa PRIVATE lampa_vk lampa_reference lampa_compare CLI11::CLI11)
target_compile_definitions(lampa PRIVATE LAMPA_VERSION="${PROJECT_VERSION}")
set_target_properties(lampa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
