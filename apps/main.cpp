// catena: certified cross-sections of the workspace of suspended CDPRs with sagging cables.
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

#include "catena/interval/selftest.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  using namespace catena::app;
  std::function<int()> action;
  if (const std::optional<int> code = parse_command_line(argc, argv, action)) return *code;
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
