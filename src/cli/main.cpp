// chanfrac: channel-fracturing design tool. Wires the subcommands; maps exceptions to exit codes:
// 0 ok, 1 a result with problems (e.g. some wells rejected), 2 bad input (std::invalid_argument, e.g. a
// corrupt table: surrogate::TableError), 3 internal error, 4 the environment failed (std::system_error:
// disk full, no permission, the store locked by another run; std::bad_alloc: out of memory).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <stdexcept>
#include <system_error>

#include "chanfrac_version.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"chanfrac: design channel-fracturing treatments (optimal time ratio τ = t_p/t_f)"};
  app.set_version_flag("--version", std::string(chanfrac::version) + " (" + chanfrac::git_commit + ")");
  app.require_subcommand(1);
  chanfrac::cli::setup_conductivity(app);
  chanfrac::cli::setup_table(app);
  chanfrac::cli::setup_design(app);
  chanfrac::cli::setup_campaign(app);
  chanfrac::cli::setup_report(app);
  chanfrac::cli::setup_dem(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version exit 0; every other parse problem is bad input (exit 2), message from CLI11.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const chanfrac::cli::UserError& e) {
    fmt::print(stderr, "chanfrac: {}\n", e.message);
    return e.code;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "chanfrac: {}\n", e.what());
    return 2;
  } catch (const std::system_error& e) {
    fmt::print(stderr, "chanfrac: environment error: {}\n", e.what());
    return 4;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "chanfrac: environment error: out of memory\n");
    return 4;
  } catch (const std::exception& e) {
    fmt::print(stderr, "chanfrac: error: {}\n", e.what());
    return 3;
  }
  return 0;
}
