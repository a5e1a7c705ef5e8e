// Starting another program without a shell: the program and its arguments are a vector of words handed to
// posix_spawnp as they are, so no character of a file name, a spec or a log (spaces, quotes, ;, |, $, `) has any
// meaning to anyone but the program itself.
#pragma once

#include <string>
#include <vector>

namespace omnigen::process {

// Runs argv[0] (looked up in PATH when it holds no '/') with the arguments argv[1..], standard input from
// /dev/null, standard output and error both into the file `log` (created or truncated), and waits for it.
// Returns its exit status (0..255), 128 + the signal number if a signal ended it, and 127 if it could not be
// started (the reason is then written into `log`, as a shell would). Throws std::invalid_argument for an empty
// argv and std::runtime_error if `log` cannot be opened.
int run(const std::vector<std::string>& argv, const std::string& log);

// The words of a command given as one string, e.g. CXX="ccache g++" -> {"ccache", "g++"}. The rule (the
// documented one, not a shell's): words are separated by spaces and tabs; a word may be quoted with "..." or
// '...' to hold spaces (the quotes are removed; "/opt/my tools/g++" is one word); no other character is special
// (no $, `, \, ;, |, *, ~: they stay in the word as written). Throws std::invalid_argument for an unclosed quote.
std::vector<std::string> command_words(const std::string& command);

// The command as text for messages: each word that holds anything but [A-Za-z0-9_./=+:,@%^-] in single quotes.
std::string shown(const std::vector<std::string>& argv);

}  // namespace omnigen::process
