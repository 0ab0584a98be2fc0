#pragma once
// One YAML input file being read (a MoveIt scene, a MotionBenchMaker request): parsing, and
// errors that name the kind of file, the file and the field.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "replan/core/error.hpp"

namespace replan {

struct YamlSource {
  std::string kind;    // "scene", "request": the first word of every message
  std::string source;  // the file name (or a label for in-memory text)

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(kind + " '" + source + "': field '" + field + "': " + what);
  }

  // The document's root, which must be a map.
  YAML::Node load_map(const std::string& yaml) const {
    YAML::Node root;
    try {
      root = YAML::Load(yaml);
    } catch (const YAML::Exception& e) {
      throw Error(kind + " '" + source + "': not valid YAML: " + e.what());
    }
    if (!root.IsMap()) fail("(top level)", "expected a map");
    return root;
  }

  // A finite number.
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n || !n.IsScalar()) fail(field, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(field, "not finite");
    return v;
  }
};

}  // namespace replan
