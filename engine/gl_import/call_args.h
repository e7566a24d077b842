// Reading a call's arguments for GlMachine's handlers: a missing or mistyped argument throws
// std::bad_variant_access, which GlMachine::execute turns into "argument missing or of the wrong type".
#pragma once

#include <cstdint>
#include <variant>
#include <vector>

#include "trace/trace_value.h"

namespace lampa::gl_import {

inline double argNum(const trace::Call& c, size_t i) {
    if (i >= c.args.size()) throw std::bad_variant_access();
    return c.args[i].toDouble();
}

inline uint64_t argUInt(const trace::Call& c, size_t i) {
    if (i >= c.args.size()) throw std::bad_variant_access();
    return c.args[i].toUInt();
}

// An enum given as a number (glTexParameterf, glTexEnvf and their v forms): GL converts the float to an integer.
// NaN, the infinities and values outside GLenum's 32 bits name no enum; converting them would be undefined
// behaviour (found by the trace fuzzer), so they become a value no GL enum has.
inline uint64_t enumOfNumber(double v) {
    if (!(v >= 0 && v < 4294967296.0)) return UINT64_MAX;
    return uint64_t(v);
}

// n numbers from argument i: one array argument (array), or n arguments from i.
inline std::vector<double> argValues(const trace::Call& c, size_t i, size_t n, bool array) {
    std::vector<double> out;
    if (array) {
        if (i >= c.args.size()) throw std::bad_variant_access();
        for (const trace::Value& v : c.args[i].asArray()) out.push_back(v.toDouble());
    } else {
        for (size_t k = 0; k < n && i + k < c.args.size(); ++k) out.push_back(c.args[i + k].toDouble());
    }
    if (out.size() < n) throw std::bad_variant_access();
    return out;
}

}  // namespace lampa::gl_import
