// What a parsed apitrace trace holds: values typed as the binary format types them, the signatures that
// name functions, enums, bitmasks and structs, and calls. Format: apitrace docs/FORMAT.markdown ("Values",
// "Calls"); docs/trace-format.md says what lampa reads and how it was checked.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace lampa::trace {

// A signature is written in full at its first occurrence and by id afterwards (FORMAT "call_sig",
// "enum_sig", "bitmask_sig", "struct_sig"). The reader owns them; values and calls share them.
struct FunctionSig {
    uint64_t id = 0;
    std::string name;
    std::vector<std::string> argNames;
};

struct EnumSig {
    uint64_t id = 0;
    std::vector<std::pair<std::string, int64_t>> values;  // name, value, in file order (version >= 3)
    // The first name whose value is v, or "" (several GL names share a value; apitrace dump shows the first).
    std::string_view nameOf(int64_t v) const;
};

struct BitmaskSig {
    uint64_t id = 0;
    std::vector<std::pair<std::string, uint64_t>> flags;  // name, value
};

struct StructSig {
    uint64_t id = 0;
    std::string name;
    std::vector<std::string> memberNames;
};

// One backtrace frame (FORMAT "Backtraces"), cached by id like the signatures.
struct StackFrame {
    uint64_t id = 0;
    std::string module, function, filename;
    uint64_t lineNumber = 0, offset = 0;
    bool hasLineNumber = false, hasOffset = false;
};

// The value types, in the order of the format's type tags 0x00..0x0f (FALSE and TRUE become one Bool).
enum class ValueKind : uint8_t {
    Null,     // 0x00 null pointer
    Bool,     // 0x01 false, 0x02 true
    SInt,     // 0x03 negative integer: the file holds the magnitude u, the value is -u (int64_t)
    UInt,     // 0x04 non-negative integer
    Float,    // 0x05 IEEE single, exact
    Double,   // 0x06 IEEE double, exact
    String,   // 0x07 character string (bytes; zero terminator implied, not stored)
    Blob,     // 0x08 binary blob
    Enum,     // 0x09 enumeration: signature + value
    Bitmask,  // 0x0a bitmask: signature + value
    Array,    // 0x0b array of values
    Struct,   // 0x0c structure: signature + one value per member
    Opaque,   // 0x0d opaque pointer (an address)
    Repr,     // 0x0e human-readable value + machine value
    WString,  // 0x0f wide string (one uint per character)
};
const char* kindName(ValueKind k);

struct Value;
struct StringValue { std::string bytes; };
struct BlobValue { std::vector<uint8_t> bytes; };
struct WStringValue { std::u32string chars; };
struct EnumValue { std::shared_ptr<const EnumSig> sig; int64_t value = 0; };
struct BitmaskValue { std::shared_ptr<const BitmaskSig> sig; uint64_t value = 0; };
struct ArrayValue { std::vector<Value> elements; };
struct StructValue { std::shared_ptr<const StructSig> sig; std::vector<Value> members; };
struct OpaqueValue { uint64_t address = 0; };
struct ReprValue { std::vector<Value> humanAndMachine; };  // exactly two: [0] human, [1] machine

struct Value {
    // Alternative i is ValueKind(i).
    std::variant<std::monostate, bool, int64_t, uint64_t, float, double, StringValue, BlobValue, EnumValue,
                 BitmaskValue, ArrayValue, StructValue, OpaqueValue, ReprValue, WStringValue>
        data;

    ValueKind kind() const { return ValueKind(data.index()); }
    bool isNull() const { return kind() == ValueKind::Null; }

    // Typed access; each throws std::bad_variant_access on another kind.
    bool asBool() const { return std::get<bool>(data); }
    float asFloat() const { return std::get<float>(data); }
    double asDouble() const { return std::get<double>(data); }
    const std::string& asString() const { return std::get<StringValue>(data).bytes; }
    const std::vector<uint8_t>& asBlob() const { return std::get<BlobValue>(data).bytes; }
    const std::u32string& asWString() const { return std::get<WStringValue>(data).chars; }
    const EnumValue& asEnum() const { return std::get<EnumValue>(data); }
    const BitmaskValue& asBitmask() const { return std::get<BitmaskValue>(data); }
    const std::vector<Value>& asArray() const { return std::get<ArrayValue>(data).elements; }
    const StructValue& asStruct() const { return std::get<StructValue>(data); }
    uint64_t asOpaque() const { return std::get<OpaqueValue>(data).address; }
    const Value& reprHuman() const { return std::get<ReprValue>(data).humanAndMachine.at(0); }
    const Value& reprMachine() const { return std::get<ReprValue>(data).humanAndMachine.at(1); }

    // Integer views as GL code wants them: SInt, UInt, Bool, Enum (its value), Bitmask, Opaque; a Repr's machine
    // value. Throws std::bad_variant_access on a non-integer kind. toUInt of a negative SInt wraps (two's
    // complement), as apitrace's toUInt does.
    int64_t toSInt() const;
    uint64_t toUInt() const;
    // Float, Double, or an integer kind converted; for the importer's float parameters.
    double toDouble() const;
};

// Call flags the file carries (FORMAT "call_detail" 0x05, trace_format.hpp FLAG_FAKE) and the one the reader
// adds. CALL_FLAG_END_FRAME and the other behaviour flags are not in the file: apitrace looks them up by
// function name at parse time (see trace_frames.h).
namespace call_flag {
inline constexpr uint32_t kFake = 1u << 0;        // the tracer made this call up (e.g. glViewport after MakeCurrent)
inline constexpr uint32_t kIncomplete = 1u << 1;  // the trace ended before the call's leave event
}  // namespace call_flag

struct Call {
    uint64_t no = 0;      // call number: enter events in file order, from 0
    uint64_t thread = 0;  // thread number
    std::shared_ptr<const FunctionSig> sig;
    std::vector<Value> args;  // index = argument number; arguments the file did not give are Null
    Value ret;                // Null when there is none (hasRet says which)
    bool hasRet = false;
    uint32_t flags = 0;  // call_flag::*
    std::vector<std::shared_ptr<const StackFrame>> backtrace;
    uint64_t fileOffset = 0;  // uncompressed stream offset of the enter event (for messages)
    uint64_t memoryCost = 0;  // bytes the reader charged to this call's values (ReadLimits::maxCallBytes)

    const std::string& name() const { return sig->name; }
    const Value& arg(size_t i) const;  // throws std::out_of_range naming the call when i is past the end
};

}  // namespace lampa::trace
