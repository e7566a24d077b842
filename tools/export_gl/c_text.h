// C source text for `lampa export-gl`: float literals that round-trip exactly, comments and identifiers made
// from untrusted scene names. No GL.
#pragma once

#include <string>
#include <string_view>

namespace lampa::export_gl {

// The shortest decimal ("%.6g" .. "%.9g") that reads back (strtof) as exactly `v`, as a C float literal:
// 0.5f, 1.0f, -2.5e-07f. Throws InputError naming `what` for a NaN or an infinity.
std::string floatLiteral(float v, std::string_view what);

// `text` safe inside a /* */ comment: printable ASCII kept, "*/", "/*" and "??" broken, anything else as '~', at most
// `limit` characters (then "...").
std::string commentText(std::string_view text, size_t limit = 80);

// `text` as part of a C identifier: letters and digits kept, runs of anything else as one '_', at most
// `limit` characters; empty when nothing is left.
std::string identifierPart(std::string_view text, size_t limit = 32);

// `text` as a C string literal's contents (quotes and backslashes escaped, non-printables as \ooo).
std::string stringLiteralText(std::string_view text);

// `bytes` as base64 (RFC 4648's alphabet, '=' padding) in C string literals of kBase64Line characters, one per
// line, indented 4, appended to `out` (a C compiler reads such a literal ten times faster than the same bytes
// as a list of numbers: docs/export-gl.md "Size"). base64TextBytes is the text appended, exactly.
inline constexpr size_t kBase64Line = 76;
void appendBase64Literal(std::string& out, const unsigned char* bytes, size_t n);
size_t base64TextBytes(size_t n);

}  // namespace lampa::export_gl
