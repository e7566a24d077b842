#include "scene/scene.h"

#include "gl/gl_mapping.h"

namespace lampa {

// glTF 2.0 section 3.9.6: a primitive without a material uses the default material: baseColorFactor
// (1,1,1,1), metallicFactor 1, roughnessFactor 1, no emission, single-sided. It goes through the same
// mapping as any other PBR material (gl_mapping.cpp, rules M1-M5): diffuse = ambient = (1,1,1,1),
// specular (0,0,0,1) (roughness 1), shininess 0, emission (0,0,0,1).
Material defaultMaterial() {
    Material m;
    m.name = "default";
    m.gl = mapping::materialFromPbr(PbrMaterialInput{});
    m.doubleSided = false;
    return m;
}

}  // namespace lampa
