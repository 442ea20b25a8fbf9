// Helpers that several catena subcommands share (defined in the cmd_*.cpp named beside each).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "catena/workspace/report.hpp"

namespace catena::app {

// A robot file path, or the name of a shipped robot in robots/ (cmd_plot.cpp).
std::filesystem::path resolve_robot(const std::string& arg);
// Runs scripts/plot_report.py with these arguments (cmd_plot.cpp).
void run_plot(const std::vector<std::string>& args);
// A report file, read and checked; bad input is an InputError of one line (cmd_verify.cpp).
catena::workspace::Report read_report(const std::string& path);

}  // namespace catena::app
