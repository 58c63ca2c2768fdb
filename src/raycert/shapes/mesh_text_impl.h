// Internal to the mesh readers (not installed): the number and token helpers that the OBJ
// reader (mesh.cpp) and the OFF, PLY and STL readers (mesh_io.cpp) share.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <string>
#include <string_view>

namespace raycert::detail {

// strtod on the whole token (decimal, C99 hexfloat, inf, nan; glibc rounds correctly;
// overflow gives ±inf, which the callers refuse as not finite).
inline bool parse_double(std::string_view tok, double& out) {
  if (tok.empty()) return false;
  const std::string s(tok);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();  // an embedded NUL ends strtod early: refused
}

// strtol (base 10) on the whole token, in range.
inline bool parse_long(std::string_view tok, long& out) {
  if (tok.empty()) return false;
  const std::string s(tok);
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

// A token as a message shows it: at most its first 32 bytes.
inline std::string shown_token(std::string_view tok) {
  return tok.size() <= 32 ? std::string(tok) : std::string(tok.substr(0, 32)) + "...";
}

}  // namespace raycert::detail
