// Text from outside (specs, logs, file names, the environment) on its way to a person or to another program:
// UTF-8 decoding, the characters a one-line free text may not hold, and escaping for terminals. docs/security.md
// says which text goes through which function.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace omnigen::safe_text {

// One UTF-8 sequence starting at s[i]: its length (1-4) and code point; 0 when the bytes there are not
// well-formed UTF-8 (a stray continuation byte, an overlong form, a surrogate, past U+10FFFF, cut off).
std::size_t utf8_next(std::string_view s, std::size_t i, char32_t& cp);

// C0 controls (tab and line feed included), DEL and the C1 controls U+0080..U+009F.
bool is_control(char32_t cp);
// Characters that change how text around them is displayed: the bidirectional embeddings, overrides and
// isolates (U+202A..U+202E, U+2066..U+2069, the marks U+200E, U+200F, U+061C) and the line and paragraph
// separators U+2028, U+2029 ("Trojan Source", CVE-2021-42574).
bool is_display_control(char32_t cp);

// The first character of `s` that a one-line free text (a description, a unit) may not hold: a control, a
// display control or a byte that is not UTF-8. `offset` is its byte offset, `what` names it, e.g.
// "U+000A (line feed)", "U+202E (bidirectional control)", "byte 0xFF (not UTF-8)".
struct Forbidden {
  std::size_t offset;
  std::string what;
};
std::optional<Forbidden> find_forbidden(std::string_view s);

// `s` with every control (except line feed and tab), display control and non-UTF-8 byte written as \xHH or
// \u{HHHH}, so that a crafted name printed to a terminal cannot move the cursor, recolour or clear the screen,
// set the window title or reorder the text. Printable text, backslashes included, is left as it is (so applying
// it twice changes nothing).
std::string for_terminal(std::string_view s);

// `s` as valid UTF-8: every byte that is not part of a well-formed sequence becomes U+FFFD.
std::string valid_utf8(std::string_view s);

}  // namespace omnigen::safe_text
