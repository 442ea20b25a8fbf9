// The one file that includes CLI11 (options.hpp says why): the Options of every subcommand and the
// parse of the command line.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "command.hpp"

namespace catena::app {

Option& Option::required() {
  o_->required();
  return *this;
}

Option& Option::show_default() {
  o_->capture_default_str();
  return *this;
}

Option& Option::non_negative() {
  o_->check(CLI::NonNegativeNumber);
  return *this;
}

Option Options::option(const std::string& name, std::string& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Options::option(const std::string& name, int& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Options::option(const std::string& name, double& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Options::option(const std::string& name, std::optional<double>& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}

void Options::flag(const std::string& name, bool& value, const std::string& help) { app_->add_flag(name, value, help); }

std::optional<int> parse_command_line(int argc, char** argv, std::function<int()>& action) {
  CLI::App app{"catena: certified workspace cross-sections of suspended cable-driven parallel robots "
               "with sagging cables"};
  app.require_subcommand(1);
  app.add_flag("-q,--quiet", global().quiet, "no progress on stderr");
  auto sorted = commands();
  std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.name < b.name; });
  for (const Command& c : sorted) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    sub->fallthrough();
    Options options(*sub);
    auto run = c.setup(options);
    sub->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "catena: error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace catena::app
