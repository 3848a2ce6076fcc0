// Names from files that predate UTF-8 (an OBJ from 3ds Max writes its material "Terraindæk" in Latin-1) going into
// formats that require it (glTF's JSON). By hand: iconv converts a whole string from one encoding, and a name may be
// partly UTF-8 already; each sequence is decided on its own here.
#pragma once

#include <string>
#include <string_view>

namespace texmap {

// True when `s` is well-formed UTF-8 (no overlong forms, no surrogates, nothing past U+10FFFF).
bool is_utf8(std::string_view s);

// `s` with every byte that is not part of a well-formed UTF-8 sequence read as Latin-1 (ISO 8859-1: the byte's
// value is its code point) and encoded in UTF-8; well-formed sequences are kept as they are.
std::string utf8_from_latin1_bytes(std::string_view s);

}  // namespace texmap
