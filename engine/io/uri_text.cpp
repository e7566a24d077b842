#include "io/uri_text.h"

namespace lampa {

std::string uriPathSegment(std::string_view segment) {
    static const char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(segment.size());
    for (const char ch : segment) {
        const unsigned char c = static_cast<unsigned char>(ch);
        const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                                c == '-' || c == '.' || c == '_' || c == '~';
        if (unreserved) {
            out += ch;
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 0xF];
        }
    }
    return out;
}

std::string relativePathUri(std::string_view path) {
    const size_t firstSlash = path.find('/');
    const bool schemeLike = path.substr(0, firstSlash).find(':') != std::string_view::npos;
    std::string out = (path.starts_with('/') || schemeLike) ? "./" : "";
    for (size_t at = 0;;) {
        const size_t end = path.find('/', at);
        out += uriPathSegment(path.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
        if (end == std::string_view::npos) break;
        out += '/';
        at = end + 1;
    }
    return out;
}

}  // namespace lampa
