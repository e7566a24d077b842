// Names that come from input files (a camera, a node, a scene file's stem, a case) become file-name
// components here, and only here (docs/reliability.md, "Names from inputs are data, never paths"). A name is
// data: whatever its bytes, the component it gives is never "", "." or "..", never starts with '.', holds
// no separator, NUL or other byte outside [A-Za-z0-9._-], and is at most kMaxNameComponent bytes, so that
// "{camera}" in a pattern, or a case folder under --out, can never leave the folder it was meant for.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>

namespace lampa {

inline constexpr size_t kMaxNameComponent = 64;  // well under the 255 bytes of a file name on Linux

// Letters, digits, '-', '_' and '.' kept, every other byte '_'; a leading '.' becomes '_' (no ".", "..",
// or hidden file); cut to maxBytes; "unnamed" when empty.
std::string fileNameComponent(std::string_view text, size_t maxBytes = kMaxNameComponent);

// Hands out names that are unique by construction: the wanted name when no earlier take() got it, else
// the wanted name with `suffix` appended, else with "-2", "-3", ... appended to that, the first that is
// free. Deterministic: the same sequence of wants gives the same names.
class UniqueNames {
public:
    struct Taken {
        std::string name;
        bool renamed = false;  // not the wanted name: callers report it
    };
    Taken take(const std::string& wanted, const std::string& suffix);
    // Marks a name as used without taking it (names fixed elsewhere).
    void reserve(const std::string& name) { used_.insert(name); }

private:
    std::set<std::string> used_;
    std::map<std::string, size_t> next_;  // base -> the next number to try
};

}  // namespace lampa
