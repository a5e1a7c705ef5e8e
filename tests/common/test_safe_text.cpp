// safe_text.hpp: UTF-8 decoding, the characters a one-line spec text may not hold, terminal escaping.
#include <doctest/doctest.h>

#include <string>

#include "safe_text.hpp"

using namespace omnigen::safe_text;

TEST_CASE("safe_text::utf8_next decodes well-formed UTF-8 and refuses the rest") {
  char32_t cp = 0;
  CHECK(utf8_next("a", 0, cp) == 1);
  CHECK(cp == U'a');
  CHECK(utf8_next("\xC2\xB5", 0, cp) == 2);  // µ
  CHECK(cp == 0xB5);
  CHECK(utf8_next("\xE2\x89\x88", 0, cp) == 3);  // ≈
  CHECK(cp == 0x2248);
  CHECK(utf8_next("\xF0\x9F\x98\x80", 0, cp) == 4);
  CHECK(cp == 0x1F600);
  CHECK(utf8_next("\xFF", 0, cp) == 0);
  CHECK(utf8_next("\x80", 0, cp) == 0);              // a continuation byte alone
  CHECK(utf8_next("\xC0\x8A", 0, cp) == 0);          // overlong newline
  CHECK(utf8_next("\xE0\x80\x8A", 0, cp) == 0);      // overlong newline, 3 bytes
  CHECK(utf8_next("\xED\xA0\x80", 0, cp) == 0);      // a surrogate
  CHECK(utf8_next("\xF4\x90\x80\x80", 0, cp) == 0);  // past U+10FFFF
  CHECK(utf8_next("\xE2\x89", 0, cp) == 0);          // cut off
}

TEST_CASE("safe_text::find_forbidden names controls, display controls and non-UTF-8 bytes") {
  CHECK_FALSE(find_forbidden("platform mass"));
  CHECK_FALSE(find_forbidden("kg m^2, \xC2\xB5m, \xE2\x89\x88 3 \\ \" ' */ ?" "?/"));
  CHECK_FALSE(find_forbidden(""));
  auto what = [](const std::string& s) { return find_forbidden(s)->what; };
  CHECK(what("mass\nint x;") == "U+000A (line feed)");
  CHECK(find_forbidden("mass\nint x;")->offset == 4);
  CHECK(what("a\tb") == "U+0009 (tab)");
  CHECK(what("a\rb") == "U+000D (carriage return)");
  CHECK(what("\x1b[2J") == "U+001B (escape)");
  CHECK(what(std::string("a\0b", 3)) == "U+0000 (NUL)");
  CHECK(what("\x7f") == "U+007F (delete)");
  CHECK(what("\xC2\x9B" "2J") == "U+009B (control character)");  // C1 CSI
  CHECK(what("x \xE2\x80\xAE y") == "U+202E (bidirectional control)");
  CHECK(what("\xE2\x81\xA6") == "U+2066 (bidirectional control)");
  CHECK(what("\xE2\x80\xA8") == "U+2028 (line separator)");
  CHECK(what("ab\xFF") == "byte 0xFF (not UTF-8)");
  CHECK(find_forbidden("ab\xFF")->offset == 2);
}

TEST_CASE("safe_text::for_terminal escapes what could rewrite a screen and nothing else") {
  CHECK(for_terminal("\x1b[2J\x1b]0;title\x07") == "\\x1b[2J\\x1b]0;title\\x07");
  CHECK(for_terminal("a\rb\bc") == "a\\x0db\\x08c");
  CHECK(for_terminal("\xC2\x9B" "31m") == "\\u{009b}31m");
  CHECK(for_terminal("x\xE2\x80\xAEy") == "x\\u{202e}y");
  CHECK(for_terminal("a\xFF") == "a\\xff");
  CHECK(for_terminal("line\n\tnext") == "line\n\tnext");
  const std::string plain = "C:\\path \"q\" 'x' \xC2\xB5 \xE2\x89\x88 ;|`$";
  CHECK(for_terminal(plain) == plain);
  const std::string once = for_terminal("\x1b[1m\xFF");
  CHECK(for_terminal(once) == once);  // idempotent: a message escaped by omnigen and again by omnisim stays readable
}

TEST_CASE("safe_text::valid_utf8 replaces bytes that are not UTF-8 by U+FFFD") {
  CHECK(valid_utf8("a\xFF" "b") == "a\xEF\xBF\xBD" "b");
  CHECK(valid_utf8("\xC0\x8A") == "\xEF\xBF\xBD\xEF\xBF\xBD");
  CHECK(valid_utf8("ok \xC2\xB5") == "ok \xC2\xB5");
}
