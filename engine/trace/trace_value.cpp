// Accessors of trace values and calls (trace_value.h).
#include "trace/trace_value.h"

#include <stdexcept>

namespace lampa::trace {

std::string_view EnumSig::nameOf(int64_t v) const {
    for (const auto& [name, value] : values)
        if (value == v) return name;
    return {};
}

const char* kindName(ValueKind k) {
    switch (k) {
        case ValueKind::Null: return "null";
        case ValueKind::Bool: return "bool";
        case ValueKind::SInt: return "sint";
        case ValueKind::UInt: return "uint";
        case ValueKind::Float: return "float";
        case ValueKind::Double: return "double";
        case ValueKind::String: return "string";
        case ValueKind::Blob: return "blob";
        case ValueKind::Enum: return "enum";
        case ValueKind::Bitmask: return "bitmask";
        case ValueKind::Array: return "array";
        case ValueKind::Struct: return "struct";
        case ValueKind::Opaque: return "opaque";
        case ValueKind::Repr: return "repr";
        case ValueKind::WString: return "wstring";
    }
    return "?";
}

int64_t Value::toSInt() const {
    switch (kind()) {
        case ValueKind::Bool: return asBool() ? 1 : 0;
        case ValueKind::SInt: return std::get<int64_t>(data);
        case ValueKind::UInt: return int64_t(std::get<uint64_t>(data));
        case ValueKind::Enum: return asEnum().value;
        case ValueKind::Bitmask: return int64_t(asBitmask().value);
        case ValueKind::Opaque: return int64_t(asOpaque());
        case ValueKind::Repr: return reprMachine().toSInt();
        default: throw std::bad_variant_access();
    }
}

uint64_t Value::toUInt() const { return uint64_t(toSInt()); }

double Value::toDouble() const {
    switch (kind()) {
        case ValueKind::Float: return double(asFloat());
        case ValueKind::Double: return asDouble();
        case ValueKind::UInt: return double(std::get<uint64_t>(data));
        case ValueKind::Repr: return reprMachine().toDouble();
        default: return double(toSInt());
    }
}

const Value& Call::arg(size_t i) const {
    if (i >= args.size())
        throw std::out_of_range("call " + std::to_string(no) + " " + name() + ": no argument " + std::to_string(i));
    return args[i];
}

}  // namespace lampa::trace
