// Every catalog planner (2D and arm) on fixed worlds and seeds with an iteration cap: status,
// iterations, cost and a checksum of the path must match the recorded fingerprints. Catches
// any change of behaviour in the planners' shared toolkit (termination, extend/connect,
// nearest-neighbour indices, adapters). REPLAN_PRINT_FINGERPRINTS=1 prints the table instead.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "arm_reference.hpp"
#include "replan/arm/arm_planners.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"

namespace replan {
namespace {

template <int D>
std::string fingerprint(const std::string& what, const PlanResult<D>& r) {
  double sum = 0.0;
  for (std::size_t i = 0; i < r.path.size(); ++i)
    for (int j = 0; j < D; ++j) sum += r.path[i][j] * static_cast<double>((i % 7) + j + 1);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %s it=%llu cost=%.17g n=%zu sum=%.17g", what.c_str(),
                std::string(to_string(r.status)).c_str(), static_cast<unsigned long long>(r.iterations),
                r.cost, r.path.size(), sum);
  return buf;
}

std::uint64_t cap_2d(const std::string& name) {
  if (name == "rrt-star" || name == "eit-star") return 1500;
  if (name == "aorrtc") return 600;
  if (name == "rrtx" || name == "rrtx-initial") return 800;
  return 100000;
}

std::vector<std::string> fingerprints_2d() {
  std::vector<std::string> out;
  for (const PlannerSpec& spec : planner_catalog()) {
    if (spec.name.rfind("ompl:", 0) == 0) continue;  // OMPL has no iteration cap: wall-clock bound
    ParamValues v;
    if (spec.name != "oracle") v["max_iterations"] = static_cast<double>(cap_2d(spec.name));
    auto planner = make_planner(spec.name, v);
    for (std::uint64_t world_seed = 1; world_seed <= 3; ++world_seed) {
      const World world = random_rectangles(world_seed);
      const std::vector<Box2> rects = world.boxes_at(0.0);
      const Vec2 start{-0.9, -0.9}, goal{0.9, 0.9};
      const Problem<2> problem{EuclideanSpace<2>(world.bounds), start, goal};
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        planner->begin_run();
        Rng rng(seed * 1000 + world_seed);
        // Three queries of one run, the view growing between them (RRT^X repairs its graph).
        SensedView view(world.bounds);
        Vec2 at = start;
        for (int q = 0; q < 3; ++q) {
          view.sense(rects, Disc{at, 0.5 + 0.4 * q});
          const Problem<2> query{problem.space, at, goal};
          const PlanResult<2> r = planner->solve(query, view, Deadline::never(), rng);
          out.push_back(fingerprint(spec.name + " w" + std::to_string(world_seed) + " s" +
                                        std::to_string(seed) + " q" + std::to_string(q),
                                    r));
          if (r.solved() && r.path.size() >= 2) at = lerp(r.path[0], r.path[1], 0.5);
        }
      }
    }
  }
  return out;
}

Vec<7> vec7(std::initializer_list<double> v) {
  Vec<7> q{};
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

std::vector<std::string> fingerprints_arm() {
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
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
  const ArmChecker7 checker(model, scene, arm_planning_checker_params());
  const Vec<7> start = vec7({-1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
  const Vec<7> goal = vec7({1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
  const Problem<7> problem =
      arm_problem(checker, {start.x.begin(), start.x.end()}, {goal.x.begin(), goal.x.end()});
  std::vector<std::string> out;
  for (const PlannerSpec& spec : arm_planner_catalog()) {
    const double cap = spec.name == "aorrtc" ? 300 : spec.name.rfind("rrt-connect", 0) == 0 ? 100000 : 800;
    auto planner = make_arm_planner(spec.name, {{"max_iterations", cap}});
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      Rng rng(seed);
      const PlanResult<7> r = planner->solve(problem, checker, Deadline::never(), rng);
      out.push_back(fingerprint("arm " + spec.name + " s" + std::to_string(seed), r));
    }
  }
  return out;
}

void compare(const std::vector<std::string>& got, const std::vector<std::string>& want) {
  if (std::getenv("REPLAN_PRINT_FINGERPRINTS") != nullptr) {
    for (const auto& s : got) std::printf("      \"%s\",\n", s.c_str());
    return;
  }
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], want[i]);
}

const std::vector<std::string> kWant2d{
    "rrt-connect w1 s1 q0 solved it=20 cost=2.8683035238398791 n=11 sum=3.1405717680406613",
    "rrt-connect w1 s1 q1 solved it=0 cost=2.4355137421582516 n=2 sum=1.9673547595644914",
    "rrt-connect w1 s1 q2 invalid_start it=0 cost=0 n=0 sum=0",
    "rrt-connect w1 s2 q0 solved it=9 cost=2.7430153794773076 n=11 sum=-1.9233144309297749",
    "rrt-connect w1 s2 q1 solved it=0 cost=2.4271795463934467 n=2 sum=1.9911350648351707",
    "rrt-connect w1 s2 q2 invalid_start it=0 cost=0 n=0 sum=0",
    "rrt-connect w2 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect w2 s1 q1 solved it=3 cost=1.7921975140487401 n=7 sum=31.742708725540247",
    "rrt-connect w2 s1 q2 solved it=1 cost=1.1899740541631108 n=5 sum=20.948768199681098",
    "rrt-connect w2 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect w2 s2 q1 solved it=2 cost=1.3778684925147278 n=6 sum=26.300894552142562",
    "rrt-connect w2 s2 q2 solved it=3 cost=1.539129374730992 n=7 sum=31.21969325880842",
    "rrt-connect w3 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect w3 s1 q1 solved it=3 cost=1.6777052462599584 n=7 sum=30.126525727758157",
    "rrt-connect w3 s1 q2 solved it=4 cost=1.4489456306953441 n=7 sum=32.543877194453394",
    "rrt-connect w3 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect w3 s2 q1 solved it=3 cost=1.9863030366031349 n=8 sum=22.371240157516208",
    "rrt-connect w3 s2 q2 solved it=2 cost=1.4620196270252412 n=6 sum=26.610912869686484",
    "rrt-connect-smoothed w1 s1 q0 solved it=20 cost=2.5976303149925908 n=6 sum=-4.3529449694175844",
    "rrt-connect-smoothed w1 s1 q1 solved it=0 cost=2.483155136919752 n=2 sum=1.8941370522550265",
    "rrt-connect-smoothed w1 s1 q2 invalid_start it=0 cost=0 n=0 sum=0",
    "rrt-connect-smoothed w1 s2 q0 solved it=9 cost=2.5869192117607094 n=6 sum=-4.0803449997272692",
    "rrt-connect-smoothed w1 s2 q1 solved it=7 cost=2.5023555289591597 n=6 sum=-2.3824427220182622",
    "rrt-connect-smoothed w1 s2 q2 solved it=11 cost=2.4064912800720037 n=6 sum=17.630808322259266",
    "rrt-connect-smoothed w2 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect-smoothed w2 s1 q1 solved it=3 cost=1.3340301001130104 n=6 sum=23.853344260737476",
    "rrt-connect-smoothed w2 s1 q2 solved it=1 cost=1.1920724793847106 n=5 sum=18.600427912181395",
    "rrt-connect-smoothed w2 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect-smoothed w2 s2 q1 solved it=2 cost=1.3326612648646321 n=5 sum=18.518697550641711",
    "rrt-connect-smoothed w2 s2 q2 solved it=3 cost=1.1495127336160327 n=5 sum=19.008018842701929",
    "rrt-connect-smoothed w3 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect-smoothed w3 s1 q1 solved it=3 cost=1.3881384559405765 n=6 sum=19.141926736554428",
    "rrt-connect-smoothed w3 s1 q2 solved it=4 cost=1.2708071103735299 n=10 sum=37.603903473078354",
    "rrt-connect-smoothed w3 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-connect-smoothed w3 s2 q1 solved it=3 cost=1.3441444670174536 n=6 sum=19.510620695274515",
    "rrt-connect-smoothed w3 s2 q2 solved it=2 cost=1.3337955583624563 n=10 sum=35.60635462104937",
    "rrt-star w1 s1 q0 solved it=1500 cost=2.5704432946206754 n=3 sum=-0.60387229479094051",
    "rrt-star w1 s1 q1 solved it=1500 cost=2.5091711281860651 n=5 sum=10.471913469671851",
    "rrt-star w1 s1 q2 solved it=1500 cost=2.5012168907226311 n=7 sum=10.404500246952091",
    "rrt-star w1 s2 q0 solved it=1500 cost=2.5913176015200197 n=6 sum=18.250048712144757",
    "rrt-star w1 s2 q1 solved it=0 cost=2.4706870590265742 n=2 sum=1.9177202172084946",
    "rrt-star w1 s2 q2 invalid_start it=0 cost=0 n=0 sum=0",
    "rrt-star w2 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-star w2 s1 q1 solved it=1500 cost=1.2825190022558433 n=5 sum=21.333713884649178",
    "rrt-star w2 s1 q2 solved it=1500 cost=1.1420918436562406 n=5 sum=19.464636326672874",
    "rrt-star w2 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-star w2 s2 q1 solved it=1500 cost=1.2817820669402629 n=6 sum=29.706845681288893",
    "rrt-star w2 s2 q2 solved it=1500 cost=1.1612303687934511 n=5 sum=21.411033130297071",
    "rrt-star w3 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-star w3 s1 q1 solved it=1500 cost=1.3078674281641771 n=5 sum=19.610603193354102",
    "rrt-star w3 s1 q2 solved it=1500 cost=1.1948711211683398 n=4 sum=14.853462615117676",
    "rrt-star w3 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "rrt-star w3 s2 q1 solved it=1500 cost=1.2969543926020606 n=5 sum=18.316370253993803",
    "rrt-star w3 s2 q2 solved it=1500 cost=1.1547667734496183 n=4 sum=13.532448207108111",
    "eit-star w1 s1 q0 solved it=1500 cost=2.5706597060527567 n=18 sum=9.0886555258449917",
    "eit-star w1 s1 q1 solved it=1500 cost=2.5382960387689963 n=34 sum=19.96413877626949",
    "eit-star w1 s1 q2 solved it=1500 cost=2.522017326389034 n=29 sum=-16.490718974413912",
    "eit-star w1 s2 q0 solved it=1500 cost=2.5861868209488925 n=20 sum=20.82815540846893",
    "eit-star w1 s2 q1 solved it=1500 cost=2.5089569883699836 n=35 sum=25.394287770280929",
    "eit-star w1 s2 q2 solved it=1500 cost=2.4972903933339889 n=30 sum=2.7518397950175864",
    "eit-star w2 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "eit-star w2 s1 q1 solved it=1500 cost=1.2833026396177836 n=32 sum=151.23643476304372",
    "eit-star w2 s1 q2 solved it=1500 cost=1.1590388613236504 n=18 sum=85.46449227106045",
    "eit-star w2 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "eit-star w2 s2 q1 solved it=1500 cost=1.2841270692915387 n=38 sum=160.21841017364648",
    "eit-star w2 s2 q2 solved it=1500 cost=1.2321605612944035 n=33 sum=145.71190637284542",
    "eit-star w3 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "eit-star w3 s1 q1 solved it=1500 cost=1.30050050821397 n=28 sum=130.42737807422276",
    "eit-star w3 s1 q2 solved it=1500 cost=1.2525335054443849 n=28 sum=126.32888232147882",
    "eit-star w3 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "eit-star w3 s2 q1 solved it=1500 cost=1.2990320919621383 n=21 sum=109.03577991172379",
    "eit-star w3 s2 q2 solved it=1500 cost=1.2220603424101146 n=23 sum=110.60801661257801",
    "aorrtc w1 s1 q0 solved it=600 cost=2.5773422070811867 n=5 sum=-1.8343939927645074",
    "aorrtc w1 s1 q1 solved it=600 cost=2.5338332910149051 n=6 sum=-5.0544381882823428",
    "aorrtc w1 s1 q2 solved it=600 cost=2.4946116212896481 n=10 sum=-13.153407610363237",
    "aorrtc w1 s2 q0 solved it=600 cost=2.5680015485328709 n=3 sum=-0.73357974347359844",
    "aorrtc w1 s2 q1 solved it=600 cost=2.5257392871784274 n=5 sum=-1.283845640615251",
    "aorrtc w1 s2 q2 solved it=600 cost=2.504793854816485 n=10 sum=-17.620671501321237",
    "aorrtc w2 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "aorrtc w2 s1 q1 solved it=600 cost=1.2798857223680145 n=3 sum=7.3816415001605247",
    "aorrtc w2 s1 q2 solved it=600 cost=1.1291903487752271 n=3 sum=7.6295936201923098",
    "aorrtc w2 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "aorrtc w2 s2 q1 solved it=600 cost=1.2790145223127787 n=3 sum=7.3042217405116237",
    "aorrtc w2 s2 q2 solved it=600 cost=1.1402064166594015 n=3 sum=7.7035545710870412",
    "aorrtc w3 s1 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "aorrtc w3 s1 q1 solved it=600 cost=1.2965214156294607 n=3 sum=7.3688235619883358",
    "aorrtc w3 s1 q2 solved it=600 cost=1.1454609954446813 n=3 sum=7.7142523345972904",
    "aorrtc w3 s2 q0 solved it=0 cost=2.545584412271571 n=2 sum=1.8",
    "aorrtc w3 s2 q1 solved it=600 cost=1.299020850779431 n=7 sum=33.543717703842496",
    "aorrtc w3 s2 q2 solved it=600 cost=1.1575164695712532 n=3 sum=7.7507975964509459",
    "rrtx w1 s1 q0 solved it=800 cost=2.5771614355668722 n=15 sum=12.668564200105608",
    "rrtx w1 s1 q1 solved it=800 cost=2.5104859654522409 n=12 sum=3.9149787975573602",
    "rrtx w1 s1 q2 solved it=800 cost=2.4800174826201791 n=12 sum=4.7506902375228828",
    "rrtx w1 s2 q0 solved it=800 cost=2.5980685335876048 n=13 sum=10.535107265925451",
    "rrtx w1 s2 q1 solved it=800 cost=2.4716691887396154 n=13 sum=13.52544328028957",
    "rrtx w1 s2 q2 solved it=800 cost=2.4077979126575877 n=13 sum=11.482668787766684",
    "rrtx w2 s1 q0 solved it=800 cost=2.5613273771385634 n=13 sum=9.0150367370746753",
    "rrtx w2 s1 q1 solved it=800 cost=2.4585593032399222 n=12 sum=9.9039834055993659",
    "rrtx w2 s1 q2 solved it=800 cost=2.4006266915169525 n=12 sum=10.787159978076858",
    "rrtx w2 s2 q0 solved it=800 cost=2.5561259875330213 n=13 sum=12.373570878183639",
    "rrtx w2 s2 q1 solved it=800 cost=2.4633026992197418 n=12 sum=13.385369074832035",
    "rrtx w2 s2 q2 solved it=800 cost=2.3433944977623131 n=12 sum=6.8327295392902636",
    "rrtx w3 s1 q0 solved it=800 cost=2.5509897176077465 n=13 sum=21.657642394308802",
    "rrtx w3 s1 q1 solved it=800 cost=2.421006157663232 n=12 sum=8.6644023786005153",
    "rrtx w3 s1 q2 solved it=800 cost=2.3888689327768571 n=12 sum=6.9740203625894885",
    "rrtx w3 s2 q0 solved it=800 cost=2.5525870954009862 n=12 sum=1.543694061956467",
    "rrtx w3 s2 q1 solved it=800 cost=2.4865230339550188 n=13 sum=15.155602394928383",
    "rrtx w3 s2 q2 solved it=800 cost=2.3520598055567228 n=12 sum=13.884159323009014",
    "rrtx-initial w1 s1 q0 solved it=112 cost=2.8597994617079849 n=13 sum=9.6744116793552166",
    "rrtx-initial w1 s1 q1 solved it=0 cost=2.7987878239112391 n=13 sum=9.7530131583189856",
    "rrtx-initial w1 s1 q2 solved it=0 cost=2.7646969573561471 n=12 sum=12.621035693451141",
    "rrtx-initial w1 s2 q0 solved it=212 cost=2.7635703306726227 n=14 sum=10.464924965379542",
    "rrtx-initial w1 s2 q1 solved it=0 cost=2.6231549249241617 n=14 sum=11.595107627599059",
    "rrtx-initial w1 s2 q2 solved it=0 cost=2.6120972427382365 n=13 sum=18.087298902157851",
    "rrtx-initial w2 s1 q0 solved it=121 cost=2.7348602983533006 n=13 sum=12.205436358581203",
    "rrtx-initial w2 s1 q1 solved it=0 cost=2.5874043779742872 n=13 sum=12.505237659878595",
    "rrtx-initial w2 s1 q2 solved it=0 cost=2.5131565256734167 n=12 sum=15.543445929589415",
    "rrtx-initial w2 s2 q0 solved it=113 cost=3.0918535787142782 n=13 sum=3.468481646665837",
    "rrtx-initial w2 s2 q1 solved it=0 cost=3.0415293851460898 n=13 sum=3.5308046461712843",
    "rrtx-initial w2 s2 q2 solved it=0 cost=3.192466596766848 n=15 sum=9.1111961389677276",
    "rrtx-initial w3 s1 q0 solved it=36 cost=3.238741061408954 n=12 sum=7.684364333279067",
    "rrtx-initial w3 s1 q1 solved it=0 cost=3.1193705307044768 n=12 sum=7.8564684962094482",
    "rrtx-initial w3 s1 q2 solved it=0 cost=3.0596852653522384 n=12 sum=7.9425205776746353",
    "rrtx-initial w3 s2 q0 solved it=73 cost=3.0084813883470836 n=12 sum=2.3875431031846786",
    "rrtx-initial w3 s2 q1 solved it=0 cost=2.9647132755104586 n=12 sum=2.4801940268422937",
    "rrtx-initial w3 s2 q2 solved it=0 cost=2.9428292190921459 n=12 sum=2.5265194886711013",
    "oracle w1 s1 q0 solved it=6 cost=2.5628754035655681 n=3 sum=-0.65641644506768193",
    "oracle w1 s1 q1 solved it=10 cost=2.5146568167830541 n=3 sum=-0.59101113788444293",
    "oracle w1 s1 q2 solved it=38 cost=2.4934561576405514 n=4 sum=1.2713969835662637",
    "oracle w1 s2 q0 solved it=6 cost=2.5628754035655681 n=3 sum=-0.65641644506768193",
    "oracle w1 s2 q1 solved it=10 cost=2.5146568167830541 n=3 sum=-0.59101113788444293",
    "oracle w1 s2 q2 solved it=38 cost=2.4934561576405514 n=4 sum=1.2713969835662637",
    "oracle w2 s1 q0 solved it=7 cost=2.545584412271571 n=2 sum=1.8",
    "oracle w2 s1 q1 solved it=84 cost=1.2783035732989807 n=3 sum=7.3940329214956808",
    "oracle w2 s1 q2 solved it=78 cost=1.1265170542423408 n=3 sum=7.7293668896752088",
    "oracle w2 s2 q0 solved it=7 cost=2.545584412271571 n=2 sum=1.8",
    "oracle w2 s2 q1 solved it=84 cost=1.2783035732989807 n=3 sum=7.3940329214956808",
    "oracle w2 s2 q2 solved it=78 cost=1.1265170542423408 n=3 sum=7.7293668896752088",
    "oracle w3 s1 q0 solved it=2 cost=2.545584412271571 n=2 sum=1.8",
    "oracle w3 s1 q1 solved it=79 cost=1.2940232056862779 n=3 sum=7.4298611769741694",
    "oracle w3 s1 q2 solved it=78 cost=1.1361329667756905 n=3 sum=7.7829144111412507",
    "oracle w3 s2 q0 solved it=2 cost=2.545584412271571 n=2 sum=1.8",
    "oracle w3 s2 q1 solved it=79 cost=1.2940232056862779 n=3 sum=7.4298611769741694",
    "oracle w3 s2 q2 solved it=78 cost=1.1361329667756905 n=3 sum=7.7829144111412507",
};

const std::vector<std::string> kWantArm{
    "arm rrt-connect s1 solved it=31 cost=6.0176177428391151 n=8 sum=111.90820637920999",
    "arm rrt-connect s2 solved it=34 cost=7.8068592911388421 n=9 sum=74.839470090069483",
    "arm rrt-connect-smoothed s1 solved it=31 cost=4.3376722361421809 n=14 sum=241.9301751169576",
    "arm rrt-connect-smoothed s2 solved it=34 cost=3.7131568198086047 n=9 sum=126.54389183034999",
    "arm rrt-star s1 solved it=800 cost=4.3154734630143938 n=4 sum=79.056346794802522",
    "arm rrt-star s2 solved it=800 cost=4.7515456480739591 n=4 sum=74.12830063422436",
    "arm eit-star s1 solved it=800 cost=4.9609896606037873 n=5 sum=104.24763295305033",
    "arm eit-star s2 solved it=800 cost=4.9176117645927597 n=4 sum=78.128903273479011",
    "arm aorrtc s1 solved it=300 cost=4.3376722361421809 n=14 sum=241.9301751169576",
    "arm aorrtc s2 solved it=300 cost=3.7131568198086047 n=9 sum=126.54389183034999",
};

TEST(PlannerFingerprints, Catalog2dUnchanged) { compare(fingerprints_2d(), kWant2d); }
TEST(PlannerFingerprints, ArmUnchanged) { compare(fingerprints_arm(), kWantArm); }

}  // namespace
}  // namespace replan
