#include "replan/robots/fr3_model.hpp"

#include "fr3_model_data.inc"

namespace replan {

RobotModel builtin_fr3() {
  RobotModel m = parse_urdf(kFr3Urdf, "built-in robots/fr3/fr3.urdf");
  apply_srdf_text(m, kFr3Srdf, "built-in robots/fr3/fr3.srdf");
  return m;
}

}  // namespace replan
