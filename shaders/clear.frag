#version 450
// The clear colour (glClearColor, clamped), as llvmpipe's quad clear writes it: a constant the colour buffer's
// conversion packs (engine/vk/clear_pipeline.cpp). Offset 16: the fixed-function layout's vertex range is 0..8.
layout(push_constant) uniform ClearValue {
    layout(offset = 16) vec4 color;
} clearValue;

layout(location = 0) out vec4 outColor;

void main() { outColor = clearValue.color; }
