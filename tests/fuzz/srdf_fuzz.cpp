// SRDF files: apply_srdf_text (robots/robot_model.hpp) on the built-in FR3 (robots/fr3_model.hpp),
// which may only remove pairs, and add_srdf_text on a description of a small two-arm tree, whose
// groups may only name its movable joints (in tree order) and whose pairs are links with spheres.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "replan/robots/fr3_model.hpp"

namespace {

const char* const kTree = R"(<robot name="tree">
  <link name="base"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="a1"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="a2"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="b1"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="ja1" type="revolute"><parent link="base"/><child link="a1"/><limit lower="-1" upper="1"/></joint>
  <joint name="ja2" type="prismatic"><parent link="a1"/><child link="a2"/><limit lower="0" upper="0.1"/></joint>
  <joint name="jb1" type="continuous"><parent link="base"/><child link="b1"/></joint>
  <joint name="jtip" type="fixed"><parent link="a2"/><child link="tip"/></joint>
</robot>)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace replan;
  static const RobotModel fr3 = builtin_fr3();
  static const RobotDescription tree = parse_robot_description(kTree, "tree.urdf");
  const std::string text = fuzz::text_of(data, size);
  RobotModel m = fr3;
  if (fuzz::clean([&] { apply_srdf_text(m, text, "fuzz.srdf"); }) &&
      m.self_pairs.size() > fr3.self_pairs.size())
    fuzz::invalid("the SRDF added self-collision pairs");

  RobotDescription d = tree;
  if (!fuzz::clean([&] { add_srdf_text(d, text, "fuzz.srdf"); })) return 0;
  if (d.warnings.size() > 1) fuzz::invalid("more than one warning for one SRDF");
  const std::vector<std::string> movable = d.movable_joints();
  for (const RobotGroup& g : d.groups) {
    std::size_t at = 0;  // the group's joints are a subsequence of the movable joints
    for (const std::string& j : g.joints) {
      while (at < movable.size() && movable[at] != j) ++at;
      if (at == movable.size())
        fuzz::invalid("group '" + g.name + "': a joint out of tree order or not movable");
      ++at;
    }
  }
  for (const auto& [a, b] : d.disabled_pairs)
    if (a < 0 || a >= b || b >= static_cast<int>(d.links.size()) ||
        d.links[static_cast<std::size_t>(a)].spheres.empty() ||
        d.links[static_cast<std::size_t>(b)].spheres.empty())
      fuzz::invalid("a disabled pair out of range or of a link without spheres");
  for (const RobotGroup& g : d.groups)
    if (!g.joints.empty()) (void)make_robot_model(d, g.name);
  return 0;
}
