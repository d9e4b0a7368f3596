// Entry point of chanfrac and chanfrac-mpi-campaign (program.hpp says which commands each has). Parses,
// runs the command, maps exceptions to exit codes (exit_code_of, the one place; exit_codes.hpp) and checks
// that standard output was written: a full disk or a closed pipe is an error, not a silent exit 0.
#include <fmt/core.h>
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "cli/cli_tree.hpp"
#include "cli/exit_codes.hpp"
#include "commands.hpp"
#include "program.hpp"
#include "text/suggest.hpp"

namespace {

using namespace chanfrac::cli;

/// Prints what went wrong and returns the exit code: the only mapping from exceptions to exit codes.
int exit_code_of(const std::exception_ptr& error, const std::string& program) {
  try {
    std::rethrow_exception(error);
  } catch (const UserError& e) {
    fmt::print(stderr, "{}: {}\n", program, e.message);
    return e.code;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "{}: {}\n", program, e.what());
    return exit_bad_input;
  } catch (const std::system_error& e) {  // disk full, no permission, the store locked by another run
    fmt::print(stderr, "{}: environment error: {}\n", program, e.what());
    return exit_internal;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "{}: environment error: out of memory\n", program);
    return exit_internal;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", program, e.what());
    return exit_internal;
  } catch (...) {
    fmt::print(stderr, "{}: error: unknown exception\n", program);
    return exit_internal;
  }
}

/// The command the parse reached (the deepest subcommand given) and its path, e.g. "chanfrac campaign run".
CLI::App* reached(CLI::App& app, std::string& path) {
  CLI::App* cur = &app;
  path = app.get_name();
  for (auto subs = cur->get_subcommands(); !subs.empty(); subs = cur->get_subcommands()) {
    cur = subs.front();
    path += " " + cur->get_name();
  }
  return cur;
}

/// A did-you-mean message for a parse error caused by an unknown command or option, if one is close.
std::optional<std::string> typo_message(CLI::App& app) {
  std::string path;
  CLI::App* cur = reached(app, path);
  for (const std::string& token : cur->remaining()) {
    if (token.size() > 1 && token[0] == '-') {
      const std::string name = token.substr(0, token.find('='));
      if (const auto c = chanfrac::text::closest(name, option_names(*cur))) {
        return fmt::format("{}: unknown option '{}' (did you mean '{}'?); see `{} --help`", path, name, *c,
                           path);
      }
    } else if (!commands_of(*cur).empty()) {
      const auto names = command_names(*cur);
      return fmt::format("{}: unknown command '{}'{}; commands: {}; see `{} --help`", path, token,
                         chanfrac::text::did_you_mean(token, names), fmt::join(names, ", "), path);
    }
  }
  return std::nullopt;
}

int parse_error_exit(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version: printed to stdout
  if (const auto m = typo_message(app)) {
    fmt::print(stderr, "{}\n", *m);
    return exit_bad_input;
  }
  app.exit(e);  // CLI11's message and "Run with --help for more information."
  return exit_bad_input;
}

/// Every command's help ends with the exit codes (after the command's own examples, if it has any).
void add_exit_codes(CLI::App& app) {
  const std::string own = app.get_footer();
  app.footer((own.empty() ? std::string(exit_codes_help) : own + "\n\n" + exit_codes_help) + "\n");
  for (CLI::App* sub : commands_of(app)) add_exit_codes(*sub);
}

/// Flushes standard output; a write that failed (disk full, closed pipe) turns an answer into exit 3.
int checked_stdout(int code, const std::string& program) {
  errno = 0;
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return code;
  const int err = errno;
  fmt::print(stderr, "{}: error: cannot write standard output: {}\n", program,
             err != 0 ? std::strerror(err) : "write error");
  return code >= exit_bad_input ? code : exit_internal;
}

/// The program proper; main() only adds a last-resort handler for what throws before the command
/// line's own handlers are in place (building the command tree, writing the error message itself).
int run(int argc, char** argv) {
  CLI::App app;
  setup_program(app);
  add_exit_codes(app);
  int code = exit_ok;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    code = parse_error_exit(app, e);
  } catch (...) {
    code = exit_code_of(std::current_exception(), app.get_name());
  }
  return checked_stdout(code, app.get_name());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::fputs(
        "error: internal error outside any command (building the command line or reporting an error)\n",
        stderr);
    return exit_internal;
  }
}
