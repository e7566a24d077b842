# SPIR-V is compiled at build time and embedded as C arrays (no .spv in git, no shader paths at run time).
set(LAMPA_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${LAMPA_SHADER_OUT})

# Each stage is built twice: smooth, and flat (LAMPA_FLAT: `flat` varyings, GL_FLAT shade model).
set(LAMPA_SHADER_HEADERS)
foreach(stage vert frag)
  foreach(variant smooth flat)
    set(src fixed_function.${stage})
    if(variant STREQUAL "flat")
      set(var fixed_function_flat_${stage})
      set(defs -DLAMPA_FLAT)
    else()
      set(var fixed_function_${stage})
      set(defs)
    endif()
    set(out ${LAMPA_SHADER_OUT}/${var}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --quiet ${defs}
              -I${CMAKE_CURRENT_SOURCE_DIR} --vn spirv_${var} --depfile ${out}.d
              -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPFILE ${out}.d
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      COMMENT "glslang ${var}")
    list(APPEND LAMPA_SHADER_HEADERS ${out})
  endforeach()
endforeach()
add_custom_target(lampa_shader_spirv DEPENDS ${LAMPA_SHADER_HEADERS})

# The shared GPU-struct header (shaders/shared) and the embedded SPIR-V.
add_library(lampa_shaders INTERFACE)
add_dependencies(lampa_shaders lampa_shader_spirv)
target_include_directories(lampa_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/shared ${LAMPA_SHADER_OUT})
