#pragma once
// Where the benchmarks find the MotionBenchMaker problems and the Panda model: the folder that
// REPLAN_SHARED_DIR names, else ../shared beside the source tree. A benchmark whose data is
// missing skips itself (SkipWithError) instead of failing the run.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace replan::bench {

// The path of `rel` in the shared data folder, or "" when it is not there.
inline std::string shared_data_path(const std::string& rel) {
  namespace fs = std::filesystem;
  std::string dir = std::string(REPLAN_SOURCE_DIR) + "/../shared";
  if (const char* e = std::getenv("REPLAN_SHARED_DIR")) dir = e;
  const std::string p = dir + "/" + rel;
  return fs::exists(p) ? p : "";
}

}  // namespace replan::bench
