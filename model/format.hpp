// Text for numbers and markup: the shortest text that reads back as the same
// double (std::to_chars), fixed-point for tables, XML escaping.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

namespace rdopt::model {

inline std::string format_number(double x) {
  if (x == 0.0) return "0";  // also -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

/// Fixed-point with `digits` decimals, never "-0.000".
inline std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

/// "x y z" of a vector's entries.
template <typename Vector>
std::string format_vector(const Vector& v) {
  std::string out;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) out += (i ? " " : "") + format_number(v[i]);
  return out;
}

/// A colour "#rrggbb" as the "r g b 1" of URDF and MJCF (no checks: catalogs validate colours).
inline std::string rgba_text(const std::string& hex) {
  std::string out;
  for (int c = 0; c < 3; ++c) out += format_number(std::stoi(hex.substr(1 + 2 * c, 2), nullptr, 16) / 255.0) + " ";
  return out + "1";
}

/// Text as XML character data or a double-quoted attribute value (URDF, SVG).
inline std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// Text inside an XML comment, which must not hold "--" nor end in '-':
/// every '-' after a '-', and a last '-', is written as the reference "&#45;"
/// (a comment's text is not parsed, so a reader sees the reference; names of
/// a catalog's modules stay recognisable, and no name can end the comment).
inline std::string xml_comment_text(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool dash = s[i] == '-';
    out += dash && ((i > 0 && s[i - 1] == '-') || i + 1 == s.size()) ? std::string("&#45;") : std::string(1, s[i]);
  }
  return out;
}

}  // namespace rdopt::model
