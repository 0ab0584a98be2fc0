#include "replan/robots/robot_model.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/random.hpp"
#include "replan/robots/sphere_robot.hpp"

namespace replan {

namespace {

using tinyxml2::XMLElement;

// "urdf 'panda.urdf': line 12: joint 'j1': ..." prefix builder.
struct Where {
  std::string kind;    // "urdf" or "srdf"
  std::string source;  // file name
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    std::string msg = kind + " '" + printable(source) + "'";
    if (e != nullptr) msg += ": line " + std::to_string(e->GetLineNum());
    throw Error(msg + ": " + what);
  }
};

// A name from the file, for a message: on one line, cut when long.
std::string q(const std::string& text) { return printable(text, 80); }

std::string element_name(const XMLElement* e) {
  std::string s = std::string("<") + q(e->Name());
  if (const char* n = e->Attribute("name")) s += " name='" + q(n) + "'";
  return s + ">";
}

// Exactly `count` finite numbers separated by spaces, each at most kMaxRobotValue in magnitude.
std::vector<double> parse_numbers(const Where& w, const XMLElement* e, const char* attribute,
                                  const std::string& text, std::size_t count) {
  std::vector<double> out;
  const char* p = text.c_str();
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(v) ||
        (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
      w.fail(e, element_name(e) + ": attribute '" + attribute + "': bad number in '" + q(text) + "'");
    if (std::abs(v) > kMaxRobotValue)
      w.fail(e, element_name(e) + ": attribute '" + attribute +
                    "': " + q(std::string(p, static_cast<std::size_t>(end - p))) +
                    " is out of range (every number in a robot file is at most " +
                    std::to_string(static_cast<int>(kMaxRobotValue)) + " in magnitude)");
    out.push_back(v);
    p = end;
  }
  if (out.size() != count)
    w.fail(e, element_name(e) + ": attribute '" + attribute + "': expected " + std::to_string(count) +
                  " numbers, got '" + q(text) + "'");
  return out;
}

double number_attribute(const Where& w, const XMLElement* e, const char* attribute, double fallback,
                        bool required) {
  const char* a = e->Attribute(attribute);
  if (a == nullptr) {
    if (required) w.fail(e, element_name(e) + ": missing attribute '" + attribute + "'");
    return fallback;
  }
  return parse_numbers(w, e, attribute, a, 1)[0];
}

// <origin xyz rpy/> (both optional, default zero) of element e; identity when absent.
RigidTransform parse_origin(const Where& w, const XMLElement* parent) {
  RigidTransform t;
  const XMLElement* o = parent->FirstChildElement("origin");
  if (o == nullptr) return t;
  if (const char* xyz = o->Attribute("xyz")) {
    const auto v = parse_numbers(w, o, "xyz", xyz, 3);
    t.translation = Vec3{{v[0], v[1], v[2]}};
  }
  if (const char* rpy = o->Attribute("rpy")) {
    const auto v = parse_numbers(w, o, "rpy", rpy, 3);
    t.rotation = rotation_from_rpy(v[0], v[1], v[2]);
  }
  return t;
}

const char* required_link_attribute(const Where& w, const XMLElement* joint, const char* child) {
  const XMLElement* e = joint->FirstChildElement(child);
  if (e == nullptr) w.fail(joint, element_name(joint) + ": missing <" + child + "> element");
  const char* link = e->Attribute("link");
  if (link == nullptr || *link == '\0')
    w.fail(e, element_name(joint) + ": <" + child + "> has no 'link' attribute");
  return link;
}

struct UrdfJoint {
  const XMLElement* element;
  std::string name, type, parent, child;
};

}  // namespace

int RobotModel::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

void RobotModel::body_frames(const double* q, RigidTransform* frames) const {
  frames[0] = RigidTransform{};
  for (int j = 0; j < dof(); ++j) {
    const RobotJoint& joint = joints[static_cast<std::size_t>(j)];
    RigidTransform motion;
    if (joint.type == JointType::revolute)
      motion.rotation = rotation_about(Vec3{{0, 0, 1}}, q[j]);
    else
      motion.translation = Vec3{{0, 0, q[j]}};
    frames[j + 1] = frames[joint.parent_body] * joint.origin * motion;
  }
}

void RobotModel::sphere_centres(const double* q, Vec3* centres) const {
  std::vector<RigidTransform> frames(static_cast<std::size_t>(bodies()));
  body_frames(q, frames.data());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const int body = links[static_cast<std::size_t>(spheres[i].link)].body;
    centres[i] = frames[static_cast<std::size_t>(body)].apply(spheres[i].centre);
  }
}

namespace {

// The URDF tree: every link and joint, walked from the root depth first.
RobotDescription parse_urdf_tree(const std::string& xml, const std::string& source) {
  const Where w{"urdf", source};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    w.fail(nullptr, std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) w.fail(nullptr, "no <robot> element");

  RobotDescription d;
  d.urdf_file = source;
  if (const char* n = robot->Attribute("name")) d.name = n;

  // Links by name, and joints.
  std::map<std::string, const XMLElement*> link_elements;
  std::vector<std::string> link_order;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* n = l->Attribute("name");
    if (n == nullptr || *n == '\0') w.fail(l, "<link> has no 'name' attribute");
    if (!link_elements.emplace(n, l).second) w.fail(l, element_name(l) + ": duplicate link name");
    link_order.push_back(n);
  }
  if (link_elements.empty()) w.fail(robot, "no <link> elements");

  std::vector<UrdfJoint> joints;
  std::map<std::string, std::size_t> joint_of_child;  // child link -> index in joints
  std::map<std::string, std::vector<std::size_t>> children;
  std::set<std::string> joint_names;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    UrdfJoint uj{j, "", "", "", ""};
    const char* n = j->Attribute("name");
    if (n == nullptr || *n == '\0') w.fail(j, "<joint> has no 'name' attribute");
    uj.name = n;
    if (!joint_names.insert(uj.name).second) w.fail(j, element_name(j) + ": duplicate joint name");
    const char* t = j->Attribute("type");
    if (t == nullptr) w.fail(j, element_name(j) + ": missing attribute 'type'");
    uj.type = t;
    uj.parent = required_link_attribute(w, j, "parent");
    uj.child = required_link_attribute(w, j, "child");
    if (!link_elements.count(uj.parent))
      w.fail(j, element_name(j) + ": parent link '" + q(uj.parent) + "' is not defined");
    if (!link_elements.count(uj.child))
      w.fail(j, element_name(j) + ": child link '" + q(uj.child) + "' is not defined");
    if (joint_of_child.count(uj.child))
      w.fail(j, element_name(j) + ": link '" + q(uj.child) + "' has two parent joints (not a tree)");
    joint_of_child[uj.child] = joints.size();
    children[uj.parent].push_back(joints.size());
    joints.push_back(uj);
  }

  std::vector<std::string> roots;
  for (const auto& n : link_order)
    if (!joint_of_child.count(n)) roots.push_back(n);
  if (roots.size() != 1)
    w.fail(robot, roots.empty() ? std::string("the joints form a cycle (no root link)")
                                : "more than one root link ('" + q(roots[0]) + "', '" + q(roots[1]) +
                                      "'): the links must form one tree");

  // Walk the tree from the root: a link is numbered when visited, its parent joint with it.
  struct Pending {
    std::string link;
    int parent_link;         // -1 for the root
    const UrdfJoint* joint;  // its parent joint
  };
  std::size_t sphere_total = 0;
  std::vector<Pending> stack{{roots[0], -1, nullptr}};
  while (!stack.empty()) {
    const Pending cur = stack.back();
    stack.pop_back();
    const int link_id = static_cast<int>(d.links.size());
    DescribedLink link;
    link.name = cur.link;
    if (cur.joint != nullptr) {
      const UrdfJoint& uj = *cur.joint;
      DescribedJoint joint;
      joint.name = uj.name;
      joint.parent_link = cur.parent_link;
      joint.child_link = link_id;
      joint.origin = parse_origin(w, uj.element);
      if (uj.type == "fixed") {
        joint.type = UrdfJointType::fixed;
      } else {
        if (uj.type != "revolute" && uj.type != "prismatic" && uj.type != "continuous")
          w.fail(uj.element, element_name(uj.element) + ": joint type '" + q(uj.type) +
                                 "' is not supported (revolute, continuous, prismatic, fixed)");
        joint.type = uj.type == "prismatic"    ? UrdfJointType::prismatic
                     : uj.type == "continuous" ? UrdfJointType::continuous
                                               : UrdfJointType::revolute;
        Vec3 axis{{1, 0, 0}};
        if (const XMLElement* a = uj.element->FirstChildElement("axis")) {
          const char* xyz = a->Attribute("xyz");
          if (xyz == nullptr) w.fail(a, element_name(uj.element) + ": <axis> has no 'xyz' attribute");
          const auto v = parse_numbers(w, a, "xyz", xyz, 3);
          axis = Vec3{{v[0], v[1], v[2]}};
        }
        const double an = norm(axis);
        if (!(an > 1e-9)) w.fail(uj.element, element_name(uj.element) + ": <axis> is zero");
        joint.axis = axis * (1.0 / an);
        if (uj.type == "continuous") {
          joint.lower = -M_PI;
          joint.upper = M_PI;
        } else {
          const XMLElement* lim = uj.element->FirstChildElement("limit");
          if (lim == nullptr) w.fail(uj.element, element_name(uj.element) + ": missing <limit> element");
          joint.lower = number_attribute(w, lim, "lower", 0.0, false);
          joint.upper = number_attribute(w, lim, "upper", 0.0, false);
          joint.velocity = number_attribute(w, lim, "velocity", 0.0, false);
          if (!(joint.velocity >= 0.0))
            w.fail(lim, element_name(uj.element) + ": <limit> velocity must not be negative");
          if (!(joint.lower < joint.upper))
            w.fail(lim, element_name(uj.element) + ": <limit> lower must be below upper");
        }
      }
      link.parent_joint = static_cast<int>(d.joints.size());
      d.joints.push_back(joint);
    }

    // Collision spheres of this link.
    const XMLElement* le = link_elements.at(cur.link);
    for (const XMLElement* c = le->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const XMLElement* g = c->FirstChildElement("geometry");
      if (g == nullptr) w.fail(c, "link '" + q(cur.link) + "': <collision> without <geometry>");
      const XMLElement* shape = g->FirstChildElement();
      if (shape == nullptr) w.fail(g, "link '" + q(cur.link) + "': empty <geometry>");
      if (std::string(shape->Name()) != "sphere")
        w.fail(shape, "link '" + q(cur.link) + "': collision geometry <" + q(shape->Name()) +
                          "> is not supported (a spherized URDF has only <sphere> collisions)");
      const double r = number_attribute(w, shape, "radius", 0.0, true);
      if (!(r > 0.0)) w.fail(shape, "link '" + q(cur.link) + "': sphere radius must be positive");
      if (sphere_total >= static_cast<std::size_t>(kMaxRobotSpheres))
        w.fail(shape, "more than " + std::to_string(kMaxRobotSpheres) + " collision spheres");
      const RigidTransform o = parse_origin(w, c);
      link.spheres.push_back(DescribedSphere{o.translation, r});
      ++sphere_total;
    }
    d.links.push_back(link);

    auto it = children.find(cur.link);
    if (it == children.end()) continue;
    // Push in reverse so that children are visited in document order.
    for (auto ci = it->second.rbegin(); ci != it->second.rend(); ++ci)
      stack.push_back({joints[*ci].child, link_id, &joints[*ci]});
  }

  // Every link must hang from the root: one that the walk did not reach has a parent chain
  // that never gets there, so it ends in a cycle of joints (every link but the root has a parent).
  if (d.links.size() != link_elements.size()) {
    std::set<std::string> reached;
    for (const DescribedLink& l : d.links) reached.insert(l.name);
    for (const std::string& name : link_order) {
      if (reached.count(name)) continue;
      std::vector<std::string> chain{name};  // up the parents until one repeats
      std::map<std::string, std::size_t> position{{name, 0}};
      while (true) {
        const std::string& parent = joints[joint_of_child.at(chain.back())].parent;
        const auto [at, fresh] = position.emplace(parent, chain.size());
        if (fresh) {
          chain.push_back(parent);
          continue;
        }
        std::string cycle;
        for (std::size_t i = at->second; i < chain.size(); ++i)
          cycle += (cycle.empty() ? "'" : ", '") + q(chain[i]) + "'";
        w.fail(joints[joint_of_child.at(parent)].element,
               "link '" + q(name) + "' is not connected to the root link '" + q(roots[0]) +
                   "': the joints of links " + cycle + " form a cycle (the links must form one tree)");
      }
    }
  }
  // Every sphere of every link was read (none is dropped with an unreached link).
  std::size_t collisions = 0;
  for (const auto& [name, e] : link_elements)
    for (const XMLElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
      ++collisions;
  if (collisions != sphere_total)
    w.fail(robot, "internal error: read " + std::to_string(sphere_total) + " of " +
                      std::to_string(collisions) + " collision spheres");

  if (std::none_of(d.joints.begin(), d.joints.end(), [](const DescribedJoint& j) { return j.movable(); }))
    w.fail(robot, "no movable joint (revolute, continuous or prismatic)");
  if (sphere_total == 0) w.fail(robot, "no collision spheres: every <collision> must hold a <sphere>");
  return d;
}

// "'a', 'b', 'c'" (the first `most`; ", ..." when there are more).
std::string name_list(const std::vector<std::string>& names, std::size_t total, std::size_t most = 10) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < most; ++i) s += (i ? ", '" : "'") + q(names[i]) + "'";
  if (total > std::min(names.size(), most)) s += ", ...";
  return s;
}

// SRDF entries skipped, gathered for one summary warning: those naming links or joints the URDF
// lacks, and <disable_collisions> of links without spheres (whose pair is never checked).
struct Skipped {
  struct Kind {
    std::size_t entries = 0;
    std::vector<std::string> names;  // distinct, the first few
    bool more = false;               // and others
    void add(const std::string& what) {
      if (std::find(names.begin(), names.end(), what) != names.end()) return;
      if (names.size() < 10)
        names.push_back(what);
      else
        more = true;
    }
    std::string list() const { return name_list(names, names.size() + (more ? 1 : 0)); }
  };
  Kind unknown, sphereless;
};

// Bounding sphere of a link: the smaller of the ones centred at the mean of the centres and at
// the middle of the spheres' box (not minimal, but tight enough).
void bound_link(RobotLink& link, const std::vector<RobotSphere>& spheres) {
  if (link.sphere_count == 0) return;
  Vec3 mean{}, lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for (int i = 0; i < link.sphere_count; ++i) {
    const RobotSphere& s = spheres[static_cast<std::size_t>(link.first_sphere + i)];
    mean += s.centre;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], s.centre[k] - s.radius);
      hi[k] = std::max(hi[k], s.centre[k] + s.radius);
    }
  }
  mean *= 1.0 / link.sphere_count;
  link.bound_radius = 1e300;
  for (const Vec3& centre : {mean, 0.5 * (lo + hi)}) {
    double br = 0.0;
    for (int i = 0; i < link.sphere_count; ++i) {
      const RobotSphere& s = spheres[static_cast<std::size_t>(link.first_sphere + i)];
      br = std::max(br, distance(centre, s.centre) + s.radius);
    }
    if (br < link.bound_radius) link.bound_centre = centre, link.bound_radius = br;
  }
}

struct ModelOptions {
  bool limit_joints = true;  // at most kMaxArmJoints
  bool check_pairs = true;   // check_always_colliding_pairs
};

RobotModel build_model(const RobotDescription& d, const std::string& group,
                       const std::map<std::string, double>& held_values, const ModelOptions& options) {
  const std::vector<std::string> planned = group_joints(d, group);
  const std::string where = "robot '" + q(d.name) + "' (urdf '" + q(d.urdf_file) + "')" +
                            (group.empty() ? std::string() : ": group '" + q(group) + "'");
  if (options.limit_joints && planned.size() > static_cast<std::size_t>(kMaxArmJoints))
    throw Error(where + ": " + std::to_string(planned.size()) + " movable joints; at most " +
                std::to_string(kMaxArmJoints));
  const std::set<std::string> in_group(planned.begin(), planned.end());
  for (const auto& [name, value] : held_values) {
    const int j = d.joint_index(name);
    if (j < 0 || !d.joints[static_cast<std::size_t>(j)].movable())
      throw Error(where + ": held joint '" + q(name) + "' is not a movable joint of the robot");
    if (!std::isfinite(value)) throw Error(where + ": held joint '" + q(name) + "': value is not finite");
  }

  RobotModel m;
  m.name = d.name;
  m.urdf_file = d.urdf_file;
  m.group = group;
  m.warnings = d.warnings;
  std::vector<int> body_of(d.links.size(), 0);
  std::vector<RigidTransform> pose_of(d.links.size());  // link frame in its body's frame
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const DescribedLink& dl = d.links[i];
    if (dl.parent_joint >= 0) {
      const DescribedJoint& dj = d.joints[static_cast<std::size_t>(dl.parent_joint)];
      const auto parent = static_cast<std::size_t>(dj.parent_link);
      const RigidTransform at_joint = pose_of[parent] * dj.origin;
      if (!dj.movable()) {
        m.fixed_joints.push_back(dj.name);
        body_of[i] = body_of[parent];
        pose_of[i] = at_joint;
      } else if (!in_group.count(dj.name)) {
        HeldJoint h{dj.name, std::clamp(0.0, dj.lower, dj.upper), dj.lower, dj.upper,
                    dj.type == UrdfJointType::continuous};
        if (auto it = held_values.find(dj.name); it != held_values.end()) {
          h.value = std::clamp(it->second, dj.lower, dj.upper);
          if (std::abs(h.value - it->second) > kJointLimitTolerance)
            m.warnings.push_back(where + ": held joint '" + q(dj.name) + "': value " +
                                 std::to_string(it->second) + " is outside its limits [" +
                                 std::to_string(dj.lower) + ", " + std::to_string(dj.upper) +
                                 "]: clamped to " + std::to_string(h.value));
        }
        RigidTransform motion;
        if (dj.type == UrdfJointType::prismatic)
          motion.translation = h.value * dj.axis;
        else
          motion.rotation = rotation_about(dj.axis, h.value);
        m.held.push_back(h);
        body_of[i] = body_of[parent];
        pose_of[i] = at_joint * motion;
      } else {
        RobotJoint joint;
        joint.name = dj.name;
        joint.type = dj.type == UrdfJointType::prismatic ? JointType::prismatic : JointType::revolute;
        joint.lower = dj.lower;
        joint.upper = dj.upper;
        joint.continuous = dj.type == UrdfJointType::continuous;
        joint.velocity = dj.velocity;
        joint.parent_body = body_of[parent];
        // Joint frame with the axis as z; the child link sits in it turned back by A^T.
        const Mat3 a_rot = rotation_with_z_axis(dj.axis);
        joint.origin = at_joint * RigidTransform{a_rot, Vec3{}};
        m.joints.push_back(joint);
        body_of[i] = m.dof();
        pose_of[i] = RigidTransform{transpose(a_rot), Vec3{}};
      }
    }
    RobotLink link;
    link.name = dl.name;
    link.body = body_of[i];
    link.pose = pose_of[i];
    link.first_sphere = static_cast<int>(m.spheres.size());
    for (const DescribedSphere& s : dl.spheres)
      m.spheres.push_back(RobotSphere{pose_of[i].apply(s.centre), s.radius, static_cast<int>(i)});
    link.sphere_count = static_cast<int>(dl.spheres.size());
    bound_link(link, m.spheres);
    m.links.push_back(link);
  }

  // Self-collision pairs: links with spheres on different bodies, less the SRDF's.
  const std::set<std::pair<int, int>> disabled(d.disabled_pairs.begin(), d.disabled_pairs.end());
  for (std::size_t a = 0; a < m.links.size(); ++a)
    for (std::size_t b = a + 1; b < m.links.size(); ++b)
      if (m.links[a].sphere_count > 0 && m.links[b].sphere_count > 0 && m.links[a].body != m.links[b].body &&
          !disabled.count({static_cast<int>(a), static_cast<int>(b)}))
        m.self_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
  if (options.check_pairs)
    for (std::string& warning : check_always_colliding_pairs(m)) m.warnings.push_back(std::move(warning));
  return m;
}

}  // namespace

int RobotDescription::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotDescription::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

const RobotGroup* RobotDescription::find_group(const std::string& group_name) const {
  for (const RobotGroup& g : groups)
    if (g.name == group_name) return &g;
  return nullptr;
}

std::vector<std::string> RobotDescription::movable_joints() const {
  std::vector<std::string> out;
  for (const DescribedJoint& j : joints)
    if (j.movable()) out.push_back(j.name);
  return out;
}

void add_srdf_text(RobotDescription& robot, const std::string& xml, const std::string& source) {
  const Where w{"srdf", source};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    w.fail(nullptr, std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const XMLElement* root = doc.FirstChildElement("robot");
  if (root == nullptr) w.fail(nullptr, "no <robot> element");
  robot.srdf_file = source;
  Skipped skipped;

  auto attribute = [&](const XMLElement* e, const char* name) -> std::string {
    const char* v = e->Attribute(name);
    if (v == nullptr || *v == '\0') w.fail(e, element_name(e) + ": missing attribute '" + name + "'");
    return v;
  };

  // Groups: their direct joints (indices), and the groups they name.
  struct RawGroup {
    const XMLElement* element;
    std::string name;
    std::set<int> joints;
    std::vector<std::pair<std::string, const XMLElement*>> subgroups;
  };
  std::vector<RawGroup> raw;
  std::map<std::string, std::size_t> raw_index;
  for (const RobotGroup& g : robot.groups) raw_index[g.name] = static_cast<std::size_t>(-1);  // earlier SRDF
  for (const XMLElement* g = root->FirstChildElement("group"); g; g = g->NextSiblingElement("group")) {
    RawGroup rg{g, attribute(g, "name"), {}, {}};
    if (raw_index.count(rg.name)) w.fail(g, element_name(g) + ": duplicate group name");
    for (const XMLElement* e = g->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string kind = e->Name();
      if (kind == "joint") {
        const std::string n = attribute(e, "name");
        const int j = robot.joint_index(n);
        if (j < 0) {
          ++skipped.unknown.entries;
          skipped.unknown.add("joint " + n);
        } else
          rg.joints.insert(j);
      } else if (kind == "link") {
        const std::string n = attribute(e, "name");
        const int l = robot.link_index(n);
        if (l < 0) {
          ++skipped.unknown.entries;
          skipped.unknown.add(n);
        } else if (robot.links[static_cast<std::size_t>(l)].parent_joint >= 0)
          rg.joints.insert(robot.links[static_cast<std::size_t>(l)].parent_joint);
      } else if (kind == "chain") {
        const std::string base = attribute(e, "base_link"), tip = attribute(e, "tip_link");
        const int b = robot.link_index(base), t = robot.link_index(tip);
        if (b < 0 || t < 0) {
          ++skipped.unknown.entries;
          if (b < 0) skipped.unknown.add(base);
          if (t < 0) skipped.unknown.add(tip);
          continue;
        }
        std::vector<int> path;
        int at = t;
        while (at != b && robot.links[static_cast<std::size_t>(at)].parent_joint >= 0) {
          const int j = robot.links[static_cast<std::size_t>(at)].parent_joint;
          path.push_back(j);
          at = robot.joints[static_cast<std::size_t>(j)].parent_link;
        }
        if (at != b)
          w.fail(e, element_name(g) + ": <chain>: tip_link '" + q(tip) + "' does not hang from base_link '" +
                        q(base) + "'");
        rg.joints.insert(path.begin(), path.end());
      } else if (kind == "group") {
        rg.subgroups.emplace_back(attribute(e, "name"), e);
      }
    }
    raw_index[rg.name] = raw.size();
    raw.push_back(std::move(rg));
  }

  // Resolve nested groups depth first; a group met again on the way down is a cycle.
  std::vector<int> state(raw.size(), 0);  // 0 new, 1 resolving, 2 done
  std::function<void(std::size_t)> resolve = [&](std::size_t i) {
    if (state[i] == 2) return;
    state[i] = 1;
    for (const auto& [name, e] : raw[i].subgroups) {
      auto it = raw_index.find(name);
      if (it == raw_index.end())
        w.fail(e, element_name(raw[i].element) + ": <group name='" + q(name) + "'> names no group");
      if (it->second == static_cast<std::size_t>(-1)) {  // defined by an earlier SRDF
        for (const std::string& jn : robot.find_group(name)->joints)
          raw[i].joints.insert(robot.joint_index(jn));
        continue;
      }
      if (state[it->second] == 1)
        w.fail(e, element_name(raw[i].element) + ": groups form a cycle through group '" + q(name) + "'");
      resolve(it->second);
      raw[i].joints.insert(raw[it->second].joints.begin(), raw[it->second].joints.end());
    }
    state[i] = 2;
  };
  for (std::size_t i = 0; i < raw.size(); ++i) resolve(i);
  for (const RawGroup& rg : raw) {
    RobotGroup g{rg.name, {}};
    for (int j : rg.joints)  // std::set: tree order
      if (robot.joints[static_cast<std::size_t>(j)].movable())
        g.joints.push_back(robot.joints[static_cast<std::size_t>(j)].name);
    robot.groups.push_back(std::move(g));
  }

  std::set<std::pair<int, int>> disabled(robot.disabled_pairs.begin(), robot.disabled_pairs.end());
  for (const XMLElement* e = root->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    int ids[2];
    const char* attrs[2] = {"link1", "link2"};
    bool unknown = false, sphereless = false;
    for (int k = 0; k < 2; ++k) {
      const char* n = e->Attribute(attrs[k]);
      if (n == nullptr) w.fail(e, std::string("<disable_collisions>: missing attribute '") + attrs[k] + "'");
      ids[k] = robot.link_index(n);
      if (ids[k] < 0) {
        unknown = true;
        skipped.unknown.add(n);
      } else if (robot.links[static_cast<std::size_t>(ids[k])].spheres.empty()) {
        sphereless = true;
        skipped.sphereless.add(n);
      }
    }
    if (unknown)
      ++skipped.unknown.entries;
    else if (sphereless)
      ++skipped.sphereless.entries;
    else
      disabled.insert({std::min(ids[0], ids[1]), std::max(ids[0], ids[1])});
  }
  robot.disabled_pairs.assign(disabled.begin(), disabled.end());

  const std::size_t total = skipped.unknown.entries + skipped.sphereless.entries;
  if (total > 0) {
    std::string m = "srdf '" + q(source) + "': skipped " + std::to_string(total) + " entries";
    if (skipped.unknown.entries > 0)
      m += "; " + std::to_string(skipped.unknown.entries) + " name links or joints that the URDF '" +
           q(robot.urdf_file) + "' lacks: " + skipped.unknown.list();
    if (skipped.sphereless.entries > 0)
      m += "; " + std::to_string(skipped.sphereless.entries) +
           " <disable_collisions> name links without collision spheres: " + skipped.sphereless.list();
    robot.warnings.push_back(m);
  }
}

RobotDescription parse_robot_description(const std::string& urdf_xml, const std::string& urdf_source,
                                         const std::string& srdf_xml, const std::string& srdf_source) {
  RobotDescription d = parse_urdf_tree(urdf_xml, urdf_source);
  if (!srdf_source.empty() || !srdf_xml.empty()) add_srdf_text(d, srdf_xml, srdf_source);
  return d;
}

RobotDescription load_robot_description(const std::string& urdf_path, const std::string& srdf_path) {
  RobotDescription d = parse_urdf_tree(read_file(urdf_path), urdf_path);
  if (!srdf_path.empty()) add_srdf_text(d, read_file(srdf_path), srdf_path);
  return d;
}

std::vector<std::string> group_joints(const RobotDescription& robot, const std::string& group) {
  if (group.empty()) return robot.movable_joints();
  const RobotGroup* g = robot.find_group(group);
  const std::string where =
      "robot '" + q(robot.name) + "'" +
      (robot.srdf_file.empty() ? std::string() : " (srdf '" + q(robot.srdf_file) + "')");
  if (g == nullptr) {
    std::vector<std::string> names;
    for (const RobotGroup& k : robot.groups) names.push_back(k.name);
    throw Error(where + ": no group '" + q(group) + "' (" +
                (names.empty() ? std::string("the robot has no groups")
                               : "groups: " + name_list(names, names.size(), 40)) +
                ")");
  }
  if (g->joints.empty()) throw Error(where + ": group '" + q(group) + "' has no movable joint");
  return g->joints;
}

RobotModel make_robot_model(const RobotDescription& robot, const std::string& group,
                            const std::map<std::string, double>& held_values) {
  return build_model(robot, group, held_values, ModelOptions{});
}

std::vector<std::string> check_always_colliding_pairs(const RobotModel& model) {
  constexpr int kSamples = 256;
  std::vector<std::pair<int, int>> candidates = model.self_pairs;
  if (candidates.empty() || model.dof() == 0) return {};
  Rng rng(0x5eed'a1ba'9a1e'0001ull);
  std::vector<double> qv(static_cast<std::size_t>(model.dof()));
  std::vector<Vec3> centres(model.spheres.size());
  auto overlap = [&](int la, int lb) {
    const RobotLink& a = model.links[static_cast<std::size_t>(la)];
    const RobotLink& b = model.links[static_cast<std::size_t>(lb)];
    for (int i = a.first_sphere; i < a.first_sphere + a.sphere_count; ++i)
      for (int k = b.first_sphere; k < b.first_sphere + b.sphere_count; ++k) {
        const double r = model.spheres[static_cast<std::size_t>(i)].radius +
                         model.spheres[static_cast<std::size_t>(k)].radius;
        if (squared_norm(centres[static_cast<std::size_t>(i)] - centres[static_cast<std::size_t>(k)]) <=
            r * r)
          return true;
      }
    return false;
  };
  for (int s = 0; s < kSamples && !candidates.empty(); ++s) {
    for (int j = 0; j < model.dof(); ++j) {
      const RobotJoint& joint = model.joints[static_cast<std::size_t>(j)];
      qv[static_cast<std::size_t>(j)] = rng.uniform(joint.lower, joint.upper);
    }
    model.sphere_centres(qv.data(), centres.data());
    std::erase_if(candidates, [&](const std::pair<int, int>& p) { return !overlap(p.first, p.second); });
  }
  std::vector<std::string> out;
  for (const auto& [a, b] : candidates) {
    const std::string na = model.links[static_cast<std::size_t>(a)].name,
                      nb = model.links[static_cast<std::size_t>(b)].name;
    out.push_back(
        "robot '" + q(model.name) + "'" +
        (model.group.empty() ? std::string() : " (group '" + q(model.group) + "')") + ": links '" + q(na) +
        "' and '" + q(nb) + "' collide in every one of " + std::to_string(kSamples) +
        " sampled configurations, so every state is in collision; if they never move apart, add to the "
        "SRDF: <disable_collisions link1=\"" +
        na + "\" link2=\"" + nb + "\" reason=\"Always\"/>");
  }
  return out;
}

RobotModel parse_urdf(const std::string& xml, const std::string& source) {
  // No SRDF: adjacent links overlap, and the SRDF's absence is the caller's choice; no check.
  return build_model(parse_urdf_tree(xml, source), "", {},
                     ModelOptions{.limit_joints = false, .check_pairs = false});
}

RobotModel load_urdf(const std::string& path) { return parse_urdf(read_file(path), path); }

void apply_srdf_text(RobotModel& model, const std::string& xml, const std::string& source) {
  const Where w{"srdf", source};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    w.fail(nullptr, std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) w.fail(nullptr, "no <robot> element");
  std::set<std::pair<int, int>> disabled;
  for (const XMLElement* d = robot->FirstChildElement("disable_collisions"); d;
       d = d->NextSiblingElement("disable_collisions")) {
    int ids[2];
    const char* attrs[2] = {"link1", "link2"};
    for (int k = 0; k < 2; ++k) {
      const char* n = d->Attribute(attrs[k]);
      if (n == nullptr) w.fail(d, std::string("<disable_collisions>: missing attribute '") + attrs[k] + "'");
      ids[k] = model.link_index(n);
      if (ids[k] < 0)
        w.fail(d, std::string("<disable_collisions>: attribute '") + attrs[k] + "': link '" + q(n) +
                      "' is not in the URDF '" + q(model.urdf_file) + "'");
    }
    disabled.insert({std::min(ids[0], ids[1]), std::max(ids[0], ids[1])});
  }
  std::erase_if(model.self_pairs, [&](const std::pair<int, int>& p) { return disabled.count(p) > 0; });
}

void apply_srdf(RobotModel& model, const std::string& path) { apply_srdf_text(model, read_file(path), path); }

RobotModel load_robot(const std::string& urdf_path, const std::string& srdf_path) {
  return make_robot_model(load_robot_description(urdf_path, srdf_path), "");
}

}  // namespace replan
