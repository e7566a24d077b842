#include "export_gl/c_text.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "io/error.h"

namespace lampa::export_gl {

std::string floatLiteral(float v, std::string_view what) {
    if (!std::isfinite(v)) throw InputError(std::string(what) + ": a value is not finite (" + std::to_string(v) + ")");
    char buf[48];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
        // 9 significant digits always identify a float; fewer when they already read back as `v`.
        if (std::strtof(buf, nullptr) == v && std::signbit(std::strtof(buf, nullptr)) == std::signbit(v)) break;
    }
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s + "f";
}

std::string commentText(std::string_view text, size_t limit) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (out.size() >= limit) return out + "...";
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') {
            out += "* ";
            continue;
        }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            out += "/ ";
            continue;
        }
        if (c == '?' && !out.empty() && out.back() == '?') {  // no trigraphs (??= ??/ ...), even in a comment
            out += ' ';
            continue;
        }
        out += (c >= 0x20 && c < 0x7f) ? char(c) : '~';
    }
    return out;
}

std::string identifierPart(std::string_view text, size_t limit) {
    std::string out;
    for (const char ch : text) {
        if (out.size() >= limit) break;
        const unsigned char c = static_cast<unsigned char>(ch);
        const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        if (alnum) out += char(c);
        else if (!out.empty() && out.back() != '_') out += '_';
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out;
}

std::string stringLiteralText(std::string_view text) {
    std::string out;
    for (const char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c >= 0x20 && c < 0x7f && c != '?') {  // '?' escaped: no trigraphs
            out += char(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\%03o", c);
            out += buf;
        }
    }
    return out;
}

void appendBase64Literal(std::string& out, const unsigned char* bytes, size_t n) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    size_t column = 0;
    const auto put = [&](char c) {
        if (column == 0) out += "    \"";
        out += c;
        if (++column == kBase64Line) {
            out += "\"\n";
            column = 0;
        }
    };
    for (size_t i = 0; i < n; i += 3) {
        const uint32_t v = uint32_t(bytes[i]) << 16 | (i + 1 < n ? uint32_t(bytes[i + 1]) << 8 : 0u) |
                           (i + 2 < n ? uint32_t(bytes[i + 2]) : 0u);
        put(kAlphabet[(v >> 18) & 63]);
        put(kAlphabet[(v >> 12) & 63]);
        put(i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=');
        put(i + 2 < n ? kAlphabet[v & 63] : '=');
    }
    if (column != 0) out += "\"\n";
    if (n == 0) out += "    \"\"\n";
}

size_t base64TextBytes(size_t n) {
    const size_t chars = 4 * ((n + 2) / 3), lines = (chars + kBase64Line - 1) / kBase64Line;
    return n == 0 ? 7 : chars + 7 * lines;  // each line: 4 spaces, two quotes, a newline
}

}  // namespace lampa::export_gl
