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
