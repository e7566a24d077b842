// The GL 1.x per-vertex lighting equation, written operation for operation in the order of the vertex
// program Mesa 22.3's ffvertex_prog.c generates (dumped with ST_DEBUG=nir; docs/exactness.md).
// Rules that matter for bit-exactness (measured):
//  - every 3-component dot product is (a.z*b.z + a.y*b.y) + a.x*b.x, last channel first (Mesa's DP3);
//  - normalisation is v * inversesqrt(dp3(v, v)) (DP3, RSQ, MUL); never dot()/normalize()/length();
//  - colours accumulate as product*factor + sum, in Mesa's order: scene colour, then per light
//    ambient, diffuse, specular.

float dp3(vec3 a, vec3 b) {
    precise float r = a.z * b.z + a.y * b.y;
    r = r + a.x * b.x;
    return r;
}

vec3 normalize3(vec3 v) {
    return v * inversesqrt(dp3(v, v));
}

// M * v as Mesa's program does it: MUL by column 0, then MADs with columns 1, 2, 3 (x first).
vec4 transform4(mat4 m, vec4 v) {
    precise vec4 r = m[0] * v.x;
    r = m[1] * v.y + r;
    r = m[2] * v.z + r;
    r = m[3] * v.w + r;
    return r;
}

// GL's LIT instruction on (N.L, N.H, -, shininess): (1, max(N.L,0), N.L > 0 ? pow(max(N.H,0), s) : 0, 1),
// with s clamped to [-128,128]. A select, never a multiply, so pow's NaN/inf cannot leak.
vec2 lit(float nDotL, float nDotH, float shininess) {
    float s = max(min(shininess, 128.0), -128.0);
    float spec = pow(max(nDotH, 0.0), s);
    return vec2(max(nDotL, 0.0), (0.0 >= nDotL) ? 0.0 : spec);
}

// Mesa's degenerate LIT for material_shininess_is_zero without attenuation:
// diffuse max(N.L,0), specular (0 < N.L) ? 1 : 0, independent of N.H.
vec2 degenerateLit(float nDotL) {
    return vec2(max(0.0, nDotL), (0.0 < nDotL) ? 1.0 : 0.0);
}
