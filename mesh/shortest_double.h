// The shortest decimal that reads back as exactly x, laid out as std::to_chars(first, last, x) lays it out (the
// shorter of fixed and scientific, fixed on a tie), byte for byte. Its digits come from fmt's Dragonbox, 1.3-1.4x
// faster than libstdc++ 12's Ryu here; writing the doubles is most of writing a large OBJ or ASCII PLY. (3M doubles
// in [-1, 1]: 36.1 -> 28.3 ns a number once the digits are copied out at fixed sizes; Dragonbox alone is 13 ns.)
#pragma once

namespace texmap {

constexpr int kShortestRoom = 32;  // bytes to leave at p (the longest shortest double is 24 characters)

// Writes x at p and returns the end (kShortestRoom bytes of room).
char* put_shortest(char* p, double x);

}  // namespace texmap
