#include "command.hpp"

#include <iostream>

namespace catena::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

bool register_command(Command c) {
  registry().push_back(std::move(c));
  return true;
}

const std::vector<Command>& commands() { return registry(); }

Global& global() {
  static Global g;
  return g;
}

void progress(const std::string& stage, const std::string& message) {
  if (global().quiet) return;
  std::cerr << "[" << stage << "] " << message << "\n";
}

}  // namespace catena::app
