// catena: certified cross-sections of the workspace of suspended CDPRs with sagging cables.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>

#include "catena/interval/selftest.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  using namespace catena::app;
  CLI::App app{"catena: certified workspace cross-sections of suspended cable-driven parallel robots "
               "with sagging cables"};
  app.require_subcommand(1);
  app.add_flag("-q,--quiet", global().quiet, "no progress on stderr");
  std::function<int()> action;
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
  // Every command starts by checking that this build's outward rounding really rounds outward.
  if (const std::string failure = catena::rounding_self_test(); !failure.empty()) {
    std::cerr << "catena: error: rounding self-test failed: " << failure << "\n";
    return 3;
  }
  try {
    return action ? action() : 0;
  } catch (const InputError& e) {
    std::cerr << "catena: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "catena: internal error: " << e.what() << "\n";
    return 1;
  }
}
