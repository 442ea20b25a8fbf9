// Options on CLI11 (options.hpp says why only this file includes it).
#include <CLI/CLI.hpp>

#include "options.hpp"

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

}  // namespace catena::app
