// Helpers that several catena subcommands share (defined in the cmd_*.cpp named beside each).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "catena/report/paving.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/robot.hpp"

namespace catena::app {

// A robot file path, or the name of a shipped robot in robots/ (cmd_plot.cpp); a name that is
// neither is returned as it is, for the reader to refuse.
std::filesystem::path resolve_robot(const std::string& arg);
// Runs scripts/plot_report.py with these arguments (cmd_plot.cpp).
void run_plot(const std::vector<std::string>& args);
// A report file, read and checked; bad input is an InputError of one line (cmd_verify.cpp).
catena::workspace::Report read_report(const std::string& path);
// Whether a file is a paving (schema catena-paving/...), and the paving, read and checked (cmd_verify.cpp).
bool is_paving(const std::string& path);
catena::workspace::Paving read_paving(const std::string& path);
// Runs verify/ on a report the tracer calls certified; it stays certified only if verify proves
// every item, and gets the verified counts, timings.verify and a note (cmd_trace.cpp). A report
// verify cannot read is an InputError; verify_or_note makes it an uncertified report with a note.
void certify_by_verify(catena::workspace::Report& rep, const catena::Robot& robot, int threads);
void verify_or_note(catena::workspace::Report& rep, const catena::Robot& robot, int threads);

}  // namespace catena::app
