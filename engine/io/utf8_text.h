// UTF-8 for the text lampa writes (JSON, JUnit XML, PNG text): any byte string made into well-formed
// UTF-8, one place for every writer (docs/reliability.md, "Text in outputs"). A path or a name may hold
// any bytes (a file name is not UTF-8 on Linux); the writers must not fail on it, nor write what their
// format forbids.
#pragma once

#include <string>
#include <string_view>

namespace lampa {

// U+FFFD REPLACEMENT CHARACTER, in UTF-8.
inline constexpr std::string_view kReplacementUtf8 = "\xEF\xBF\xBD";

// True when `text` is well-formed UTF-8 (RFC 3629, Unicode §3.9 table 3-7): no overlong form, no
// surrogate (U+D800..U+DFFF, also the CESU-8 form of a "lone surrogate"), nothing past U+10FFFF, no
// truncated sequence.
bool isValidUtf8(std::string_view text);

// `text` as well-formed UTF-8: every ill-formed sequence replaced by one U+FFFD per maximal subpart
// (Unicode §3.9, "U+FFFD Substitution of Maximal Subparts": the practice of nlohmann::json's
// error_handler_t::replace and of browsers, so no valid character after a bad byte is lost), and every
// code point `allowed` rejects replaced by U+FFFD too. `allowed` null: every scalar value is kept.
std::string toValidUtf8(std::string_view text, bool (*allowed)(char32_t) = nullptr);

}  // namespace lampa
