// Round-tripping text of trace values (trace_print.h).
#include "trace/trace_print.h"

#include <cstdio>

namespace lampa::trace {

std::string formatFloat(float f) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.9g", double(f));
    return buf;
}

std::string formatDouble(double d) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    return buf;
}

namespace {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20 || c >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

std::string list(const std::vector<Value>& values) {
    std::string out = "{";
    for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + formatValue(values[i]);
    return out + "}";
}

std::string hex(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace

std::string formatValue(const Value& v) {
    switch (v.kind()) {
        case ValueKind::Null: return "NULL";
        case ValueKind::Bool: return v.asBool() ? "true" : "false";
        case ValueKind::SInt:
        case ValueKind::UInt: return v.kind() == ValueKind::SInt ? std::to_string(v.toSInt()) : std::to_string(v.toUInt());
        case ValueKind::Float: return formatFloat(v.asFloat());
        case ValueKind::Double: return formatDouble(v.asDouble());
        case ValueKind::String: return quoted(v.asString());
        case ValueKind::Blob: return "blob(" + std::to_string(v.asBlob().size()) + ")";
        case ValueKind::Enum: {
            const std::string_view n = v.asEnum().sig->nameOf(v.asEnum().value);
            return n.empty() ? std::to_string(v.asEnum().value) : std::string(n);
        }
        case ValueKind::Bitmask: {
            // Flags in signature order; a zero-valued first flag names the value 0; what is left prints in hex.
            const BitmaskValue& b = v.asBitmask();
            std::string out;
            uint64_t left = b.value;
            for (const auto& [name, bit] : b.sig->flags) {
                if ((bit == 0 && b.value == 0) || (bit != 0 && (left & bit) == bit)) {
                    out += (out.empty() ? "" : " | ") + name;
                    left &= ~bit;
                    if (bit == 0) break;
                }
            }
            if (left || out.empty()) out += (out.empty() ? "" : " | ") + hex(left);
            return out;
        }
        case ValueKind::Array: return list(v.asArray());
        case ValueKind::Struct: {
            const StructValue& s = v.asStruct();
            std::string out = "{";
            for (size_t i = 0; i < s.members.size(); ++i)
                out += (i ? ", " : "") + s.sig->memberNames[i] + " = " + formatValue(s.members[i]);
            return out + "}";
        }
        case ValueKind::Opaque: return hex(v.asOpaque());
        case ValueKind::Repr: return formatValue(v.reprHuman());
        case ValueKind::WString: {
            std::string out = "L\"";
            for (char32_t c : v.asWString()) {
                if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
                    out += char(c);
                } else {
                    char buf[16];
                    std::snprintf(buf, sizeof buf, "\\U%08x", unsigned(c));
                    out += buf;
                }
            }
            return out + "\"";
        }
    }
    return "?";
}

std::string formatCall(const Call& c) {
    std::string out = std::to_string(c.no) + " " + c.name() + "(";
    for (size_t i = 0; i < c.args.size(); ++i) {
        if (i) out += ", ";
        if (i < c.sig->argNames.size()) out += c.sig->argNames[i] + " = ";
        out += formatValue(c.args[i]);
    }
    out += ")";
    if (c.hasRet) out += " = " + formatValue(c.ret);
    if (c.flags & call_flag::kFake) out += " // fake";
    if (c.flags & call_flag::kIncomplete) out += " // incomplete";
    return out;
}

}  // namespace lampa::trace
