#include "io/file_names.h"

#include <algorithm>

namespace lampa {

std::string fileNameComponent(std::string_view text, size_t maxBytes) {
    std::string out;
    out.reserve(std::min(text.size(), maxBytes));
    for (char c : text) {
        if (out.size() == maxBytes) break;
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                          c == '_' || c == '.';
        out += keep ? c : '_';
    }
    if (out.empty()) return "unnamed";
    if (out.front() == '.') out.front() = '_';  // ".", "..", ".hidden": never a special or hidden name
    return out;
}

UniqueNames::Taken UniqueNames::take(const std::string& wanted, const std::string& suffix) {
    if (used_.insert(wanted).second) return {wanted, false};
    const std::string base = wanted + suffix;
    if (used_.insert(base).second) return {base, true};
    // Counting on from where the last take of this base stopped keeps n takes of one name linear.
    for (size_t& n = next_.try_emplace(base, 2).first->second;; ++n) {
        std::string candidate = base + "-" + std::to_string(n);
        if (used_.insert(candidate).second) return {std::move(candidate), true};
    }
}

}  // namespace lampa
