#include "safe_text.hpp"

#include <cstdio>

namespace omnigen::safe_text {

std::size_t utf8_next(std::string_view s, std::size_t i, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  std::size_t n = 0;
  char32_t min = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2, cp = b0 & 0x1Fu, min = 0x80;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, cp = b0 & 0x0Fu, min = 0x800;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, cp = b0 & 0x07u, min = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

bool is_control(char32_t cp) { return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F); }

bool is_display_control(char32_t cp) {
  return cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) ||
         cp == 0x2028 || cp == 0x2029;
}

namespace {

std::string code_point_name(char32_t cp) {
  char b[16];
  std::snprintf(b, sizeof b, "U+%04X", static_cast<unsigned>(cp));
  std::string s = b;
  switch (cp) {
    case 0x00: return s + " (NUL)";
    case 0x09: return s + " (tab)";
    case 0x0A: return s + " (line feed)";
    case 0x0D: return s + " (carriage return)";
    case 0x1B: return s + " (escape)";
    case 0x7F: return s + " (delete)";
    case 0x2028: return s + " (line separator)";
    case 0x2029: return s + " (paragraph separator)";
    default: break;
  }
  return s + (is_control(cp) ? " (control character)" : " (bidirectional control)");
}

std::string hex_byte(unsigned char c) {
  char b[8];
  std::snprintf(b, sizeof b, "\\x%02x", c);
  return b;
}

}  // namespace

std::optional<Forbidden> find_forbidden(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_next(s, i, cp);
    if (n == 0) {
      char b[32];
      std::snprintf(b, sizeof b, "byte 0x%02X (not UTF-8)", static_cast<unsigned char>(s[i]));
      return Forbidden{i, b};
    }
    if (is_control(cp) || is_display_control(cp)) return Forbidden{i, code_point_name(cp)};
    i += n;
  }
  return std::nullopt;
}

std::string for_terminal(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_next(s, i, cp);
    if (n == 0) {
      out += hex_byte(static_cast<unsigned char>(s[i++]));
      continue;
    }
    if (cp == '\n' || cp == '\t' || !(is_control(cp) || is_display_control(cp))) {
      out.append(s.substr(i, n));
    } else if (cp < 0x80) {
      out += hex_byte(static_cast<unsigned char>(cp));
    } else {
      char b[16];
      std::snprintf(b, sizeof b, "\\u{%04x}", static_cast<unsigned>(cp));
      out += b;
    }
    i += n;
  }
  return out;
}

std::string valid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_next(s, i, cp);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace omnigen::safe_text
