// The registry of catena subcommands and what they share: errors, progress (output files:
// output.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "options.hpp"

namespace catena::app {

// Bad input of any kind: main prints "catena: error: <what>" on one line and exits with 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A subcommand: its name, one line of help, and a setup that declares its options on `sub`
// and returns the action to run once they are parsed (the action returns the exit code).
struct Command {
  std::string name;
  std::string help;
  std::function<std::function<int()>(Options& sub)> setup;
};

// Called from a static initialiser in each cmd_*.cpp.
bool register_command(Command c);
const std::vector<Command>& commands();

// Parses the command line into the commands() (cli.cpp). The given command's action is stored in
// `action` and nullopt returned; otherwise the exit code: 0 after help, 2 after a parse error,
// printed as "catena: error: <what>" on one line.
std::optional<int> parse_command_line(int argc, char** argv, std::function<int()>& action);

// Options every command has.
struct Global {
  bool quiet = false;
};
Global& global();

// Progress on stderr ("[stage] count/total"), silent with --quiet.
void progress(const std::string& stage, const std::string& message);

}  // namespace catena::app
