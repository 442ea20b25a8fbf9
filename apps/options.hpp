// The options a subcommand declares, without CLI11: <CLI/CLI.hpp> costs seconds of compile time and
// hundreds of KB of weak code in every file that includes it, so the commands see only this
// (cli.cpp implements it).
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace catena::app {

// An option just declared, for what some options add to it.
class Option {
 public:
  explicit Option(CLI::Option* o) : o_(o) {}
  Option& required();      // must be given
  Option& show_default();  // help shows the value it has before parsing ("INT=1")
  Option& non_negative();  // a negative number is a parse error
 private:
  CLI::Option* o_;
};

// A subcommand's options. NAME is "--long", "-s,--long", or a positional's name (no dash); the
// help of each type is CLI11's (TEXT, INT, FLOAT).
class Options {
 public:
  explicit Options(CLI::App& app) : app_(&app) {}
  Option option(const std::string& name, std::string& value, const std::string& help);
  Option option(const std::string& name, int& value, const std::string& help);
  Option option(const std::string& name, double& value, const std::string& help);
  Option option(const std::string& name, std::optional<double>& value, const std::string& help);
  void flag(const std::string& name, bool& value, const std::string& help);

 private:
  CLI::App* app_;
};

}  // namespace catena::app
