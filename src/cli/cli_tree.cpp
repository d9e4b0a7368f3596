// Command-tree queries over CLI11's App (see cli_tree.hpp).
#include "cli/cli_tree.hpp"

#include <CLI/CLI.hpp>

namespace chanfrac::cli {

std::vector<CLI::App*> commands_of(CLI::App& app) {
  return app.get_subcommands([](CLI::App* s) { return !s->get_name().empty(); });
}

std::vector<std::string> command_names(CLI::App& app) {
  std::vector<std::string> names;
  for (CLI::App* s : commands_of(app)) names.push_back(s->get_name());
  return names;
}

std::vector<std::string> option_names(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  for (CLI::App* group : app.get_subcommands([](CLI::App* s) { return s->get_name().empty(); })) {
    for (auto& n : option_names(*group)) names.push_back(std::move(n));
  }
  return names;
}

std::vector<std::string> command_paths(CLI::App& app) {
  std::vector<std::string> paths;
  for (CLI::App* s : commands_of(app)) {
    paths.push_back(s->get_name());
    for (const auto& below : command_paths(*s)) paths.push_back(s->get_name() + " " + below);
  }
  return paths;
}

}  // namespace chanfrac::cli
