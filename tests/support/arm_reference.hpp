#pragma once
// Test-only references for the arm, built independently of src/replan/robots: the URDF tree
// parsed here with tinyxml2 and walked with Eigen transforms (no folding of fixed joints, no
// axis re-framing), SRDF pairs parsed here, and brute-force collision in double precision.
#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "replan/collision/primitives.hpp"

namespace replan::test {

// Joint values by joint name (what ReferenceRobot takes) for a model's movable joints.
template <class Model, class Config>
std::map<std::string, double> joint_map(const Model& m, const Config& q) {
  std::map<std::string, double> r;
  for (std::size_t j = 0; j < m.joints.size(); ++j) r[m.joints[j].name] = q[static_cast<int>(j)];
  return r;
}

// The shared reference directory (STANDARDS.md): REPLAN_SHARED_DIR, else
// REPLAN_SOURCE_DIR/../shared, else /work/shared; "" when none exists.
inline std::string shared_dir() {
  namespace fs = std::filesystem;
  if (const char* e = std::getenv("REPLAN_SHARED_DIR"); e && fs::is_directory(e)) return e;
  const fs::path s = fs::path(REPLAN_SOURCE_DIR) / ".." / "shared";
  if (fs::is_directory(s)) return s.string();
  if (fs::is_directory("/work/shared")) return "/work/shared";
  return "";
}

// The path of a shared file, or "" (the caller skips) when it is absent.
inline std::string shared_file(const std::string& rel) {
  const std::string d = shared_dir();
  if (d.empty()) return "";
  const std::string p = d + "/" + rel;
  return std::filesystem::exists(p) ? p : "";
}

#define REPLAN_REQUIRE_SHARED(var, rel)                     \
  const std::string var = ::replan::test::shared_file(rel); \
  if (var.empty())                                          \
  GTEST_SKIP() << "shared reference file " << (rel) << " not found (set REPLAN_SHARED_DIR); skipping"

inline std::string fr3_urdf() { return std::string(REPLAN_SOURCE_DIR) + "/robots/fr3/fr3.urdf"; }
inline std::string fr3_srdf() { return std::string(REPLAN_SOURCE_DIR) + "/robots/fr3/fr3.srdf"; }

// The arm tests' small scene in front of the FR3: a table, a post on it and a ball beside it.
inline Scene table_post_ball_scene() {
  Scene scene;
  BoxObstacle table;
  table.centre = Vec3{{0.55, 0.0, -0.02}};
  table.half_extents = Vec3{{0.3, 0.6, 0.02}};
  scene.boxes.push_back(table);
  CylinderObstacle post;
  post.centre = Vec3{{0.55, 0.0, 0.35}};
  post.half_height = 0.35;
  post.radius = 0.05;
  scene.cylinders.push_back(post);
  scene.spheres.push_back({Vec3{{0.35, 0.35, 0.75}}, 0.08});
  return scene;
}

struct RefSphere {
  std::string link;
  Eigen::Vector3d centre;  // in the link frame
  double radius;
};

class ReferenceRobot {
 public:
  ReferenceRobot(const std::string& urdf, const std::string& srdf) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile(urdf.c_str()), tinyxml2::XML_SUCCESS);
    const auto* robot = doc.FirstChildElement("robot");
    for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
      const std::string name = l->Attribute("name");
      links_.push_back(name);
      for (auto* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
        const auto* s = c->FirstChildElement("geometry")->FirstChildElement("sphere");
        spheres_.push_back({name, origin(c).translation(), s->DoubleAttribute("radius")});
      }
    }
    for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      Joint jt;
      jt.name = j->Attribute("name");
      jt.type = j->Attribute("type");
      jt.parent = j->FirstChildElement("parent")->Attribute("link");
      jt.child = j->FirstChildElement("child")->Attribute("link");
      jt.origin = origin(j);
      jt.axis = Eigen::Vector3d(1, 0, 0);
      if (auto* a = j->FirstChildElement("axis")) jt.axis = vec(a->Attribute("xyz")).normalized();
      parent_joint_[jt.child] = joints_.size();
      joints_.push_back(jt);
    }
    if (!srdf.empty()) {
      tinyxml2::XMLDocument sd;
      EXPECT_EQ(sd.LoadFile(srdf.c_str()), tinyxml2::XML_SUCCESS);
      for (auto* d = sd.FirstChildElement("robot")->FirstChildElement("disable_collisions"); d;
           d = d->NextSiblingElement("disable_collisions")) {
        disabled_.insert({d->Attribute("link1"), d->Attribute("link2")});
        disabled_.insert({d->Attribute("link2"), d->Attribute("link1")});
      }
    }
  }

  const std::vector<RefSphere>& spheres() const { return spheres_; }

  // World transform of a link; q maps movable joint names to values.
  Eigen::Isometry3d link_pose(const std::string& link, const std::map<std::string, double>& q) const {
    auto it = parent_joint_.find(link);
    if (it == parent_joint_.end()) return Eigen::Isometry3d::Identity();
    const Joint& j = joints_[it->second];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == "revolute" || j.type == "continuous")
      motion.linear() = Eigen::AngleAxisd(q.at(j.name), j.axis).toRotationMatrix();
    else if (j.type == "prismatic")
      motion.translation() = q.at(j.name) * j.axis;
    return link_pose(j.parent, q) * j.origin * motion;
  }

  // World centres of every sphere, in URDF document order.
  std::vector<Eigen::Vector3d> centres(const std::map<std::string, double>& q) const {
    std::vector<Eigen::Vector3d> out;
    std::map<std::string, Eigen::Isometry3d> poses;
    for (const auto& s : spheres_) {
      auto it = poses.find(s.link);
      if (it == poses.end()) it = poses.emplace(s.link, link_pose(s.link, q)).first;
      out.push_back(it->second * s.centre);
    }
    return out;
  }

  // The moving body of a link: the nearest ancestor reached through a movable joint.
  std::string body_of(const std::string& link) const {
    auto it = parent_joint_.find(link);
    if (it == parent_joint_.end()) return link;
    const Joint& j = joints_[it->second];
    return j.type == "fixed" ? body_of(j.parent) : link;
  }

  bool pair_checked(const std::string& a, const std::string& b) const {
    return a != b && body_of(a) != body_of(b) && !disabled_.count({a, b});
  }

  // Smallest clearance (distance minus radii; <= 0 is a collision) of the robot against the
  // scene and, when self is set, against itself.
  double clearance(const std::map<std::string, double>& q, const Scene& scene, bool self) const {
    const auto c = centres(q);
    double best = 1e300;
    if (self && checked_.empty()) {
      checked_.assign(spheres_.size() * spheres_.size(), 0);
      for (std::size_t i = 0; i < spheres_.size(); ++i)
        for (std::size_t k = 0; k < spheres_.size(); ++k)
          checked_[i * spheres_.size() + k] = pair_checked(spheres_[i].link, spheres_[k].link);
    }
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      const Vec3 p{{c[i].x(), c[i].y(), c[i].z()}};
      const double r = spheres_[i].radius;
      auto consider = [&](double sq) { best = std::min(best, std::sqrt(sq) - r); };
      for (const auto& o : scene.spheres) consider(squared_distance(p, o));
      for (const auto& o : scene.capsules) consider(squared_distance(p, o));
      for (const auto& o : scene.cylinders) consider(squared_distance(p, o));
      for (const auto& o : scene.boxes) consider(squared_distance(p, o));
      for (const auto& o : scene.points)
        consider(std::pow(std::max(0.0, distance(p, o) - scene.point_radius), 2));
      if (!self) continue;
      for (std::size_t k = i + 1; k < spheres_.size(); ++k)
        if (checked_[i * spheres_.size() + k])
          best = std::min(best, (c[i] - c[k]).norm() - r - spheres_[k].radius);
    }
    return best;
  }

 private:
  struct Joint {
    std::string name, type, parent, child;
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
  };
  static Eigen::Vector3d vec(const char* s) {
    std::istringstream in(s ? s : "0 0 0");
    Eigen::Vector3d v;
    in >> v.x() >> v.y() >> v.z();
    return v;
  }
  static Eigen::Isometry3d origin(const tinyxml2::XMLElement* e) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const auto* o = e->FirstChildElement("origin");
    if (!o) return t;
    const Eigen::Vector3d rpy = vec(o->Attribute("rpy"));
    t.translation() = vec(o->Attribute("xyz"));
    t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
  }
  std::vector<std::string> links_;
  std::vector<RefSphere> spheres_;
  std::vector<Joint> joints_;
  std::map<std::string, std::size_t> parent_joint_;
  std::set<std::pair<std::string, std::string>> disabled_;
  mutable std::vector<char> checked_;  // sphere pair i, k checked for self collision
};

// The model's spheres in URDF document order (the reference's order): match by link and rank.
template <class Model>
std::vector<int> model_order(const Model& m, const ReferenceRobot& ref) {
  std::vector<int> order;
  std::map<std::string, int> seen;
  for (const auto& s : ref.spheres()) {
    const int l = m.link_index(s.link);
    EXPECT_GE(l, 0) << s.link;
    order.push_back(m.links[static_cast<std::size_t>(l)].first_sphere + seen[s.link]++);
  }
  return order;
}

}  // namespace replan::test
