#include "replan/incremental/trace_svg.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace replan {

namespace {

constexpr double kPixels = 600.0;

struct Frame {
  Box2 bounds;
  double sx(double x) const { return (x - bounds.lo[0]) / (bounds.hi[0] - bounds.lo[0]) * kPixels; }
  double sy(double y) const { return (bounds.hi[1] - y) / (bounds.hi[1] - bounds.lo[1]) * kPixels; }
  double len(double d) const { return d / (bounds.hi[0] - bounds.lo[0]) * kPixels; }
};

void polyline(std::ostringstream& s, const Frame& f, const Path<2>& p, const char* style) {
  if (p.size() < 2) return;
  s << "<polyline fill='none' " << style << " points='";
  for (const auto& q : p) s << f.sx(q[0]) << "," << f.sy(q[1]) << " ";
  s << "'/>\n";
}

// The square region worth showing: what the robot sensed and travelled, with a margin,
// inside the world's bounds.
Box2 region_of_interest(const World& world, const RunRecord& run) {
  Box2 r{world.start, world.start};
  auto grow = [&](const Vec2& p, double pad) {
    for (int i = 0; i < 2; ++i) {
      r.lo[i] = std::min(r.lo[i], p[i] - pad);
      r.hi[i] = std::max(r.hi[i], p[i] + pad);
    }
  };
  grow(world.goal, 0.0);
  for (const auto& p : run.global_path) grow(p, 0.0);
  for (const auto& q : run.query_records) grow(q.start, run.sensor_range);
  const double side = std::max(r.hi[0] - r.lo[0], r.hi[1] - r.lo[1]) * 1.3 + 0.05;
  Box2 out;
  for (int i = 0; i < 2; ++i) {
    const double world_side = world.bounds.hi[i] - world.bounds.lo[i];
    const double s = std::min(side, world_side);
    const double c =
        std::clamp(0.5 * (r.lo[i] + r.hi[i]), world.bounds.lo[i] + s / 2, world.bounds.hi[i] - s / 2);
    out.lo[i] = c - s / 2;
    out.hi[i] = c + s / 2;
  }
  return out;
}

}  // namespace

std::string run_to_svg(const World& world, const RunRecord& run, const std::string& title) {
  const Frame f{region_of_interest(world, run)};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kPixels << "' height='" << kPixels + 40
    << "' viewBox='0 -40 " << kPixels << " " << kPixels + 40 << "'>\n";
  s << "<text x='4' y='-22' font-family='sans-serif' font-size='14'>" << title << "</text>\n";
  s << "<text x='4' y='-6' font-family='sans-serif' font-size='11'>"
    << "seed " << run.seed << ": " << std::setprecision(4)
    << (run.success ? "reached goal" : std::string(to_string(run.outcome))) << ", path length "
    << run.path_length << ", " << run.queries << " queries, solution time " << run.solution_time
    << " s</text>\n";
  s << "<rect x='0' y='0' width='" << kPixels << "' height='" << kPixels
    << "' fill='#d9d9d9'/>\n";  // unsensed: assumed free
  for (const auto& q : run.query_records)
    s << "<circle cx='" << f.sx(q.start[0]) << "' cy='" << f.sy(q.start[1]) << "' r='"
      << f.len(run.sensor_range) << "' fill='white'/>\n";
  for (const auto& o : world.obstacles) {
    const Box2 b = o.box;
    s << "<rect x='" << f.sx(b.lo[0]) << "' y='" << f.sy(b.hi[1]) << "' width='" << f.len(b.hi[0] - b.lo[0])
      << "' height='" << f.len(b.hi[1] - b.lo[1]) << "' fill='#4a4a4a' fill-opacity='0.55'/>\n";
  }
  for (const auto& q : run.query_records)
    polyline(s, f, q.planned, "stroke='#1f77b4' stroke-opacity='0.35' stroke-width='1'");
  polyline(s, f, run.global_path, "stroke='#2ca02c' stroke-width='2.5'");
  s << "<circle cx='" << f.sx(world.start[0]) << "' cy='" << f.sy(world.start[1])
    << "' r='5' fill='#006400'/>\n";
  s << "<circle cx='" << f.sx(world.goal[0]) << "' cy='" << f.sy(world.goal[1])
    << "' r='5' fill='#d62728'/>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace replan
