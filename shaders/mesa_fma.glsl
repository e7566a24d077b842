// llvmpipe's fused multiply-add (lp_build_fmuladd: LLVM's llvm.fmuladd, one rounding on a CPU with FMA, as
// the x86-64 machines lampa runs on have) where Mesa's draw module and rasteriser use it for GL and lampa must
// compute the same value. lavapipe lowers GLSL's fma() to a multiply and an add (gallivm's lower_ffma32), so it
// is computed in double here: the product of two floats is exact in a double; the sum rounds once to 53 bits,
// then to a float, which differs from one rounding only where the double lies exactly half-way between floats.
float mesa_fma(float a, float b, float c) {
    precise double r = double(a) * double(b) + double(c);
    return float(r);
}
