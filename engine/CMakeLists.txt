# The layers below Vulkan, each a folder that includes only the folders before it (tools/check_layers.sh,
# run by ctest): io (files, JSON, text) <- image (images, PNG) <- gl (the GL model, its enums, textures and
# limits, Mesa's maths) <- scene (lampa's scene, the frame plan, the state key) <- gltf (the loader and
# validator). One library, lampa_core.
file(GLOB LAMPA_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gltf/*.cpp)
add_library(lampa_core STATIC ${LAMPA_CORE_SOURCES})
target_include_directories(lampa_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_core PUBLIC glm::glm nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB Threads::Threads lampa_shaders)

# engine/vk: the Vulkan renderer.
file(GLOB LAMPA_VK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp)
add_library(lampa_vk STATIC ${LAMPA_VK_SOURCES})
target_link_libraries(lampa_vk PUBLIC lampa_core Vulkan::Vulkan lampa_shaders)

# engine/trace: apitrace's binary trace format (snappy chunks), read call by call. No Vulkan, no GL.
pkg_check_modules(SNAPPY REQUIRED IMPORTED_TARGET snappy)
file(GLOB LAMPA_TRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trace/*.cpp)
add_library(lampa_trace STATIC ${LAMPA_TRACE_SOURCES})
target_include_directories(lampa_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_trace PUBLIC lampa_core PkgConfig::SNAPPY)

# engine/gl_import: a GL 1.x state machine over apitrace calls; an imported frame as glTF. No Vulkan, no GL.
file(GLOB LAMPA_GL_IMPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl_import/*.cpp)
add_library(lampa_gl_import STATIC ${LAMPA_GL_IMPORT_SOURCES})
target_include_directories(lampa_gl_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lampa_gl_import PUBLIC lampa_trace lampa_core)
