// The command lines of both programs, through CLI11 (header-only; docs/cli.md): one help layout and one way to
// turn what CLI11 rejects into a UserError (exit status 2) whose message names the flag.
//
// Help: "usage: <synopsis>", the command's description, its options with theirs, then the footer (the prose that
// does not belong to one option). Unknown options and stray arguments are collected (allow_extras) and reported
// here, so every command says "unknown option '--x'" the same way.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "omnigen/user_error.hpp"

namespace omnigen::command_line {

class Help : public CLI::Formatter {
 public:
  Help() {
    column_width(24);
    label("Positionals", "arguments");
  }

  // The synopsis printed after "usage: " for `app` (default: its name).
  void synopsis(const CLI::App* app, std::string text) { synopsis_[app] = std::move(text); }

  // "  --name VALUE" then the description from column 24 (on the next line when the name reaches it).
  std::string make_option(const CLI::Option* opt, bool is_positional) const override {
    const std::size_t width = get_column_width();
    std::string out = "  " + make_option_name(opt, is_positional) + make_option_opts(opt);
    out += out.size() < width ? std::string(width - out.size(), ' ') : "\n" + std::string(width, ' ');
    for (char c : make_option_desc(opt)) out += c == '\n' ? "\n" + std::string(width, ' ') : std::string(1, c);
    return out + "\n";
  }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return CLI::Formatter::make_help(app, name, mode);
    const auto s = synopsis_.find(app);
    std::string out = "usage: " + (s != synopsis_.end() ? s->second : name) + "\n";
    if (!app->get_description().empty()) out += "  " + app->get_description() + "\n";
    out += make_positionals(app) + make_groups(app, mode) + make_subcommands(app, mode);
    if (!app->get_footer().empty()) out += "\n" + app->get_footer() + "\n";
    return out;
  }

 private:
  std::map<const CLI::App*, std::string> synopsis_;
};

// A program's root: --help and --version, unknown arguments collected, each option taking one value per use and
// refused when given twice; subcommands made after this inherit all of it.
inline std::shared_ptr<Help> setup(CLI::App& app) {
  auto help = std::make_shared<Help>();
  app.formatter(help);
  app.option_defaults()->group("options");
  app.set_help_flag("-h,--help", "this text");
  app.allow_extras();
  return help;
}

// A command declared on the command line and what runs it once parsed (returning the exit status).
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

// A subcommand in the root's commands list.
inline CLI::App* command(CLI::App& root, Help& help, const std::string& name, const std::string& summary,
                         const std::string& synopsis, const std::string& footer = "") {
  CLI::App* sub = root.add_subcommand(name, summary);
  sub->group("commands");
  sub->allow_extras();
  sub->get_help_ptr()->group("options");
  help.synopsis(sub, synopsis);
  sub->footer(footer);  // not the root's, which a subcommand inherits
  return sub;
}

// The first argument no option of the selected command took, as a usage error; before any command, the name of
// a command that does not exist.
inline void check_strays(const CLI::App& app) {
  const std::vector<std::string> left = app.remaining(true);
  if (left.empty()) return;
  const std::string& a = left.front();
  if (a.size() > 1 && a[0] == '-') throw UserError("unknown option '" + a + "'");
  if (app.get_subcommands().empty()) throw UserError("unknown command '" + a + "' (" + app.get_name() + " --help lists them)");
  throw UserError("unexpected argument '" + a + "'");
}

// The name a program's messages start with: "omnisim", or "omnisim plan" once argv names one of its commands.
inline std::string program(const CLI::App& app, int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  const auto named = app.get_subcommands([&](const CLI::App* c) { return c->get_name() == first; });
  return named.empty() ? app.get_name() : app.get_name() + " " + first;
}

// What the parsed command `cmd` was given, by option name ("-o", "--json"; a flag as "1"; the last value of an
// option given more than once, which only repeatable options can be), for the commands' own checks.
inline std::map<std::string, std::string> given(const CLI::App& cmd) {
  std::map<std::string, std::string> out;
  for (const CLI::Option* o : cmd.get_options()) {
    if (o->count() == 0 || o->get_positional() || o == cmd.get_help_ptr()) continue;
    out[o->get_name()] = o->get_type_size() == 0 || o->results().empty() ? std::string("1") : o->results().back();
  }
  return out;
}

// CLI11's message about `e` in the words of the rest of the program.
inline std::string message(const CLI::ParseError& e) {
  const std::string what = e.what();
  const auto colon = what.find(": ");
  const std::string name = colon == std::string::npos ? "" : what.substr(0, colon);
  const auto ends = [&](const std::string& tail) {
    return what.size() >= tail.size() && what.compare(what.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && !name.empty()) {
    if (ends(" missing")) return "option " + name + " expects a value";
    if (what.find("At Most 1 required") != std::string::npos) return "option " + name + " is given more than once";
  }
  return what;
}

// Parses the command line. Returns 0 when --help was asked for (and printed), nullopt to go on; what CLI11
// refuses and any stray argument throw UserError.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();  // the selected command's
    return 0;
  } catch (const CLI::ParseError& e) {
    throw UserError(message(e));
  }
  check_strays(app);
  return std::nullopt;
}

}  // namespace omnigen::command_line
