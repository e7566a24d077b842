#include "io/utf8_text.h"

#include <cstddef>

namespace lampa {
namespace {

// The well-formed sequence at text[i]: its length (1..4) and code point, or 0 with `bad` set to the
// length of the maximal subpart to replace (at least 1). Unicode §3.9 table 3-7: the second byte's range
// depends on the first (E0: A0..BF, no overlong; ED: 80..9F, no surrogate; F0: 90..BF; F4: 80..8F, no
// value past U+10FFFF); C0, C1 and F5..FF never start a sequence.
size_t sequenceAt(std::string_view text, size_t i, char32_t& cp, size_t& bad) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[i + k]); };
    const unsigned char c = byte(0);
    if (c < 0x80) {
        cp = c;
        return 1;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the second byte's range
    if (c >= 0xC2 && c <= 0xDF) {
        len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    }
    if (len == 0) {
        bad = 1;
        return 0;
    }
    cp = c & (len == 2 ? 0x1F : len == 3 ? 0x0F : 0x07);
    for (size_t k = 1; k < len; ++k) {
        const bool inRange = i + k < text.size() && byte(k) >= (k == 1 ? lo : 0x80) && byte(k) <= (k == 1 ? hi : 0xBF);
        if (!inRange) {
            bad = k;  // the lead byte and the continuations that fitted: one maximal subpart
            return 0;
        }
        cp = (cp << 6) | (byte(k) & 0x3F);
    }
    return len;
}

}  // namespace

bool isValidUtf8(std::string_view text) {
    char32_t cp = 0;
    size_t bad = 0;
    for (size_t i = 0; i < text.size();) {
        const size_t len = sequenceAt(text, i, cp, bad);
        if (len == 0) return false;
        i += len;
    }
    return true;
}

std::string toValidUtf8(std::string_view text, bool (*allowed)(char32_t)) {
    std::string out;
    out.reserve(text.size());
    char32_t cp = 0;
    size_t bad = 0;
    for (size_t i = 0; i < text.size();) {
        const size_t len = sequenceAt(text, i, cp, bad);
        if (len != 0 && (!allowed || allowed(cp))) {
            out.append(text.substr(i, len));
            i += len;
        } else {
            out += kReplacementUtf8;
            i += len != 0 ? len : bad;
        }
    }
    return out;
}

}  // namespace lampa
