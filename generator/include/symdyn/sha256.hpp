#pragma once
// SHA-256 of a byte string, as lowercase hex (for the generated header's banner).

#include <string>

namespace symdyn {
std::string sha256_hex(const std::string& bytes);
}  // namespace symdyn
