#pragma once
// The robots of VAMP's resources (UR5, Fetch, Baxter: spherized URDF, SRDF, MotionBenchMaker
// problems) are not in this repository: REPLAN_VAMP_RESOURCES names the directory that holds
// ur5/, fetch/ and baxter/ (each *_spherized.urdf, *.srdf, problems/FAMILY/requestNNNN.yaml).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace replan::test {

// The file under $REPLAN_VAMP_RESOURCES, or "" when the variable is unset or the file absent.
inline std::string vamp_file(const std::string& rel) {
  const char* dir = std::getenv("REPLAN_VAMP_RESOURCES");
  if (dir == nullptr || *dir == '\0') return "";
  const std::filesystem::path p = std::filesystem::path(dir) / rel;
  return std::filesystem::exists(p) ? p.string() : "";
}

}  // namespace replan::test

#define REPLAN_REQUIRE_VAMP(var, rel)                                                                 \
  const std::string var = ::replan::test::vamp_file(rel);                                             \
  if (var.empty())                                                                                    \
  GTEST_SKIP() << "needs VAMP's robot resources: set REPLAN_VAMP_RESOURCES to the directory holding " \
               << (rel) << " (not in this repository)"
