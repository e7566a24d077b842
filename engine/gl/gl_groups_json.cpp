#include "gl/gl_groups_json.h"

namespace lampa {
namespace {

using nlohmann::json;

template <int N, typename T>
json vec(const glm::vec<N, T>& v) {
    json a = json::array();
    for (int i = 0; i < N; ++i) a.push_back(v[i]);
    return a;
}

template <typename E>
std::string gl(E e) {
    return std::string("GL_") + toString(e);
}

json lightJson(const GlLight& l) {
    return {{"enabled", l.enabled}, {"ambient", vec(l.ambient)}, {"diffuse", vec(l.diffuse)},
            {"specular", vec(l.specular)}, {"position", vec(l.position)}, {"spotDirection", vec(l.spotDirection)},
            {"spotExponent", l.spotExponent}, {"spotCutoff", l.spotCutoff},
            {"constantAttenuation", l.constantAttenuation}, {"linearAttenuation", l.linearAttenuation},
            {"quadraticAttenuation", l.quadraticAttenuation}};
}

json materialJson(const GlMaterialFace& m) {
    return {{"ambient", vec(m.ambient)}, {"diffuse", vec(m.diffuse)}, {"specular", vec(m.specular)},
            {"emission", vec(m.emission)}, {"shininess", m.shininess}};
}

}  // namespace

json groupsJson(const GlGroups& g) {
    json lights = json::array();
    for (const GlLight& l : g.lighting.lights) lights.push_back(lightJson(l));
    json clipPlanes = json::array();
    for (size_t i = 0; i < g.transform.clipPlanes.size(); ++i)
        clipPlanes.push_back({{"enabled", g.transform.clipPlaneEnabled[i]}, {"plane", vec(g.transform.clipPlanes[i])}});
    const LightingGroup& l = g.lighting;
    const ColorBufferGroup& c = g.color;
    return {
        {"GL_CURRENT_BIT", {{"color", vec(g.current.color)}, {"normal", vec(g.current.normal)},
                            {"textureCoords", vec(g.current.texCoord)}}},
        {"GL_LIGHTING_BIT",
         {{"lighting", l.enabled}, {"lights", lights},
          {"lightModel", {{"ambient", vec(l.model.ambient)}, {"localViewer", l.model.localViewer},
                          {"twoSide", l.model.twoSide.value_or(false)}, {"colorControl", gl(l.model.colorControl)}}},
          {"shadeModel", gl(l.shadeModel)},
          {"material", {{"front", materialJson(l.material[0])}, {"back", materialJson(l.material[1])}}},
          {"colorMaterial", {{"enabled", l.colorMaterial.enabled}, {"face", gl(l.colorMaterial.face)},
                             {"mode", gl(l.colorMaterial.mode)}}}}},
        {"GL_POLYGON_BIT",
         {{"cullFace", g.polygon.cullEnabled}, {"cullFaceMode", gl(g.polygon.cullFace)},
          {"frontFace", gl(g.polygon.frontFace)},
          {"polygonMode", {gl(g.polygon.mode[0]), gl(g.polygon.mode[1])}},
          {"polygonSmooth", g.polygon.smooth}, {"polygonStipple", g.polygon.stipple},
          {"polygonOffsetFill", g.polygon.offset.fill}, {"polygonOffsetLine", g.polygon.offset.line},
          {"polygonOffsetPoint", g.polygon.offset.point}, {"polygonOffsetFactor", g.polygon.offset.factor},
          {"polygonOffsetUnits", g.polygon.offset.units}}},
        {"GL_TRANSFORM_BIT", {{"matrixMode", gl(g.transform.matrixMode)}, {"normalize", g.transform.normalize},
                              {"rescaleNormal", g.transform.rescaleNormal}, {"clipPlanes", clipPlanes}}},
        {"GL_VIEWPORT_BIT", {{"viewport", vec(g.viewport.box)},
                             {"depthRange", {g.viewport.depthRange.near, g.viewport.depthRange.far}}}},
        {"GL_DEPTH_BUFFER_BIT", {{"depthTest", g.depth.test}, {"depthFunc", gl(g.depth.func)},
                                 {"depthWritemask", g.depth.mask}, {"depthClearValue", g.depth.clear}}},
        {"GL_STENCIL_BUFFER_BIT",
         {{"stencilTest", g.stencil.test}, {"stencilFunc", gl(g.stencil.func)}, {"stencilRef", g.stencil.ref},
          {"stencilValueMask", g.stencil.valueMask}, {"stencilWritemask", g.stencil.writeMask},
          {"stencilFail", gl(g.stencil.fail)}, {"stencilPassDepthFail", gl(g.stencil.depthFail)},
          {"stencilPassDepthPass", gl(g.stencil.depthPass)}, {"stencilClearValue", g.stencil.clear}}},
        {"GL_COLOR_BUFFER_BIT",
         {{"colorClearValue", vec(c.clearColor)}, {"alphaTest", c.alphaTest}, {"alphaTestFunc", gl(c.alphaFunc)},
          {"alphaTestRef", c.alphaRef}, {"blend", c.blend.enabled}, {"blendSrcRGB", gl(c.blend.srcRGB)},
          {"blendDstRGB", gl(c.blend.dstRGB)}, {"blendSrcAlpha", gl(c.blend.srcAlpha)},
          {"blendDstAlpha", gl(c.blend.dstAlpha)}, {"blendEquationRGB", gl(c.blend.equationRGB)},
          {"blendEquationAlpha", gl(c.blend.equationAlpha)}, {"blendColor", vec(c.blend.color)}, {"colorLogicOp", c.logic.enabled}, {"logicOpMode", gl(c.logic.op)},
          {"colorWritemask", {c.colorMask[0], c.colorMask[1], c.colorMask[2], c.colorMask[3]}},
          {"dither", c.dither}}},
        {"GL_SCISSOR_BIT", {{"scissorTest", g.scissor.test}, {"scissorBox", vec(g.scissor.box)}}},
        {"GL_FOG_BIT", {{"fog", g.fog.enabled}, {"fogMode", gl(g.fog.mode)}, {"fogDensity", g.fog.density},
                        {"fogStart", g.fog.start}, {"fogEnd", g.fog.end}, {"fogColor", vec(g.fog.color)}, {"fogIndex", g.fog.index},
                        {"fogCoordSrc", g.fog.fromCoord ? "GL_FOG_COORD" : "GL_FRAGMENT_DEPTH"}}},
        {"GL_LINE_BIT", {{"lineWidth", g.line.width}, {"lineSmooth", g.line.smooth}, {"lineStipple", g.line.stipple},
                         {"lineStippleRepeat", g.line.stippleFactor}, {"lineStipplePattern", g.line.stipplePattern}}},
        {"GL_POINT_BIT", {{"pointSize", g.point.size}, {"pointSmooth", g.point.smooth}}},
        {"GL_MULTISAMPLE_BIT", {{"multisample", g.multisample.enabled}}},
        {"GL_EVAL_BIT", {{"autoNormal", g.eval.autoNormal}}},
        {"GL_LIST_BIT", {{"listBase", g.list.base}}},
    };
}

}  // namespace lampa
