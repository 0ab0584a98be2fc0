#include "replan/robots/robot_model.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"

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

RobotModel parse_urdf(const std::string& xml, const std::string& source) {
  const Where w{"urdf", source};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    w.fail(nullptr, std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) w.fail(nullptr, "no <robot> element");

  RobotModel model;
  model.urdf_file = source;
  if (const char* n = robot->Attribute("name")) model.name = n;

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

  // Walk the tree from the root, folding fixed joints into their body.
  std::map<int, std::string> movable_child_of_body;  // body -> the movable joint it carries
  struct Pending {
    std::string link;
    int body;
    RigidTransform pose;  // link in body
  };
  std::vector<Pending> stack{{roots[0], 0, RigidTransform{}}};
  while (!stack.empty()) {
    const Pending cur = stack.back();
    stack.pop_back();
    RobotLink link;
    link.name = cur.link;
    link.body = cur.body;
    link.pose = cur.pose;
    const int link_id = static_cast<int>(model.links.size());

    // Collision spheres of this link.
    const XMLElement* le = link_elements.at(cur.link);
    link.first_sphere = static_cast<int>(model.spheres.size());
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
      if (model.spheres.size() >= static_cast<std::size_t>(kMaxRobotSpheres))
        w.fail(shape, "more than " + std::to_string(kMaxRobotSpheres) + " collision spheres");
      const RigidTransform o = parse_origin(w, c);
      model.spheres.push_back(RobotSphere{cur.pose.apply(o.translation), r, link_id});
    }
    link.sphere_count = static_cast<int>(model.spheres.size()) - link.first_sphere;
    if (link.sphere_count > 0) {
      // Bounding sphere: the smaller of the ones centred at the mean of the centres and at
      // the middle of the spheres' box (not minimal, but tight enough).
      Vec3 mean{}, lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
      for (int i = 0; i < link.sphere_count; ++i) {
        const RobotSphere& s = model.spheres[static_cast<std::size_t>(link.first_sphere + i)];
        mean += s.centre;
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], s.centre[d] - s.radius);
          hi[d] = std::max(hi[d], s.centre[d] + s.radius);
        }
      }
      mean *= 1.0 / link.sphere_count;
      link.bound_radius = 1e300;
      for (const Vec3& centre : {mean, 0.5 * (lo + hi)}) {
        double br = 0.0;
        for (int i = 0; i < link.sphere_count; ++i) {
          const RobotSphere& s = model.spheres[static_cast<std::size_t>(link.first_sphere + i)];
          br = std::max(br, distance(centre, s.centre) + s.radius);
        }
        if (br < link.bound_radius) link.bound_centre = centre, link.bound_radius = br;
      }
    }
    model.links.push_back(link);

    auto it = children.find(cur.link);
    if (it == children.end()) continue;
    // Push in reverse so that children are visited in document order.
    for (auto ci = it->second.rbegin(); ci != it->second.rend(); ++ci) {
      const UrdfJoint& uj = joints[*ci];
      const RigidTransform origin = parse_origin(w, uj.element);
      if (uj.type == "fixed") {
        stack.push_back({uj.child, cur.body, cur.pose * origin});
        continue;
      }
      if (uj.type != "revolute" && uj.type != "prismatic" && uj.type != "continuous")
        w.fail(uj.element, element_name(uj.element) + ": joint type '" + q(uj.type) +
                               "' is not supported (revolute, continuous, prismatic, fixed)");
      if (movable_child_of_body.count(cur.body))
        w.fail(uj.element, element_name(uj.element) + ": not a chain: the body of link '" + q(cur.link) +
                               "' already carries movable joint '" + q(movable_child_of_body[cur.body]) +
                               "'");
      movable_child_of_body[cur.body] = uj.name;
      // Each body carries at most one movable joint, so bodies are numbered base to tip.
      if (cur.body != model.dof()) w.fail(uj.element, element_name(uj.element) + ": not a chain");
      RobotJoint joint;
      joint.name = uj.name;
      joint.parent_body = cur.body;
      joint.type = uj.type == "prismatic" ? JointType::prismatic : JointType::revolute;
      Vec3 axis{{1, 0, 0}};
      if (const XMLElement* a = uj.element->FirstChildElement("axis")) {
        const char* xyz = a->Attribute("xyz");
        if (xyz == nullptr) w.fail(a, element_name(uj.element) + ": <axis> has no 'xyz' attribute");
        const auto v = parse_numbers(w, a, "xyz", xyz, 3);
        axis = Vec3{{v[0], v[1], v[2]}};
      }
      const double an = norm(axis);
      if (!(an > 1e-9)) w.fail(uj.element, element_name(uj.element) + ": <axis> is zero");
      axis *= 1.0 / an;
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
      // Joint frame with the axis as z; the child link sits in it turned back by A^T.
      const Mat3 a_rot = rotation_with_z_axis(axis);
      joint.origin = cur.pose * origin * RigidTransform{a_rot, Vec3{}};
      model.joints.push_back(joint);
      const int new_body = model.dof();
      stack.push_back({uj.child, new_body, RigidTransform{transpose(a_rot), Vec3{}}});
    }
  }

  // Every link must hang from the root: one that the walk did not reach has a parent chain
  // that never gets there, so it ends in a cycle of joints (every link but the root has a parent).
  if (model.links.size() != link_elements.size()) {
    std::set<std::string> reached;
    for (const RobotLink& l : model.links) reached.insert(l.name);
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
  if (collisions != model.spheres.size())
    w.fail(robot, "internal error: read " + std::to_string(model.spheres.size()) + " of " +
                      std::to_string(collisions) + " collision spheres");

  if (model.joints.empty()) w.fail(robot, "no movable joint (revolute, continuous or prismatic)");
  if (model.spheres.empty()) w.fail(robot, "no collision spheres: every <collision> must hold a <sphere>");

  // Default self-collision pairs: links with spheres on different bodies.
  for (std::size_t a = 0; a < model.links.size(); ++a)
    for (std::size_t b = a + 1; b < model.links.size(); ++b)
      if (model.links[a].sphere_count > 0 && model.links[b].sphere_count > 0 &&
          model.links[a].body != model.links[b].body)
        model.self_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
  return model;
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
  RobotModel m = load_urdf(urdf_path);
  if (!srdf_path.empty()) apply_srdf(m, srdf_path);
  return m;
}

}  // namespace replan
