#pragma once
// A readable report rebuilt from raw summary files (the JSON that `replan run --summary`
// writes): one Markdown table row per run set, with the configuration that produced it.
#include <string>
#include <vector>

namespace replan {

// Reads every summary file and renders a Markdown report; throws replan::Error naming the
// file and field when one is unreadable or incomplete.
std::string markdown_report(const std::vector<std::string>& summary_files);

}  // namespace replan
