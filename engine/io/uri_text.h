// File names as URI references (RFC 3986), for the links lampa writes: report.html's href, src and CSS
// url(), and the buffer URI of an imported .gltf. A name may hold any bytes -- ':', '#', '?', '%', quotes,
// spaces, bytes that are not UTF-8 -- and must still name exactly that file, relative to the document,
// and never be read as a scheme ("javascript:"), an authority ("//host") or a query or fragment.
#pragma once

#include <string>
#include <string_view>

namespace lampa {

// One path segment, percent-encoded (RFC 3986 §2.1, §3.3): every byte but the unreserved ALPHA, DIGIT,
// '-', '.', '_' and '~' as %XX. "a b:c.png" -> "a%20b%3Ac.png".
std::string uriPathSegment(std::string_view segment);

// A relative path ('/' between folders, "." and ".." kept) as a relative-path reference: each segment
// encoded as above, so no ':' is left to start a scheme (§4.2), and "./" in front when the path starts
// with '/' or its first segment held a ':' (a rooted or scheme-like first segment stays relative).
// "javascript:alert(1)/lampa.png" -> "./javascript%3Aalert%281%29/lampa.png".
std::string relativePathUri(std::string_view path);

}  // namespace lampa
