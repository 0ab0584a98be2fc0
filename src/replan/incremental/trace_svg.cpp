#include "replan/incremental/trace_svg.hpp"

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

}  // namespace

std::string run_to_svg(const World& world, const RunRecord& run, const std::string& title) {
  const Frame f{world.bounds};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kPixels << "' height='" << kPixels + 40
    << "' viewBox='0 -40 " << kPixels << " " << kPixels + 40 << "'>\n";
  s << "<text x='4' y='-22' font-family='sans-serif' font-size='14'>" << title << "</text>\n";
  s << "<text x='4' y='-6' font-family='sans-serif' font-size='12'>"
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
    s << "<rect x='" << f.sx(b.lo[0]) << "' y='" << f.sy(b.hi[1]) << "' width='"
      << f.len(b.hi[0] - b.lo[0]) << "' height='" << f.len(b.hi[1] - b.lo[1])
      << "' fill='#4a4a4a' fill-opacity='0.55'/>\n";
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
