#pragma once
// The figure step of `replan experiment report`: runs scripts/figures.py (matplotlib) on the
// figure data the library writes. It lives in the CLI because the library starts no processes.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "replan/experiments/report.hpp"

namespace replan::cli {

// The figure script: `given` (--figures-script), else $REPLAN_FIGURES_SCRIPT, else where CMake
// installs it relative to the installed CLI (bindir/../share/replan/figures.py), else this
// build's source tree. "" when none exists.
std::string find_figures_script(const std::optional<std::string>& given);

// Runs `python script FIGURES.json DIR --formats ...`, its output kept in DIR/figures.log, and
// shows its "figure K/N" lines on `progress` (a redrawn bar on a terminal; nullptr: silent).
experiments::FigureDrawer figure_drawer(const std::string& python, const std::string& script,
                                        const std::vector<std::string>& formats, std::ostream* progress);

}  // namespace replan::cli
