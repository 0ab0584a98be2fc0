// Parameter tables: one per parameter struct, used by the 2D and the arm catalogs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "replan/arm/arm_planners.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/error.hpp"
#include "replan/planners/planner_params.hpp"

namespace replan {
namespace {

using ::testing::HasSubstr;

struct Inner {
  double cut = 0.5;
};
// Members declared in another order than the table lists them: names bind to members.
struct Example {
  bool flag = true;
  Inner inner{};
  std::uint8_t small = 3;
  double range = 0.25;
  int count = 7;
};

ParamTable<Example> example_table() {
  ParamTable<Example> t;
  t.add<&Example::range>("range", 0, 10, "a length")
      .add<&Example::count>("count", 0, 100, "a count")
      .add<&Example::flag>("flag", 0, 1, "a switch")
      .add<&Example::inner, &Inner::cut>("cut", 0, 1, "a nested member")
      .add<&Example::small>("small", 0, 255, "a byte");
  return t;
}

TEST(ParamTable, DefaultsAndTypesComeFromTheMembers) {
  const std::vector<ParamSpec> specs = example_table().specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].name, "range");
  EXPECT_EQ(specs[0].default_value, 0.25);
  EXPECT_EQ(specs[0].type, ParamType::real);
  EXPECT_EQ(specs[1].default_value, 7);
  EXPECT_EQ(specs[1].type, ParamType::integer);
  EXPECT_EQ(specs[2].default_value, 1);
  EXPECT_EQ(specs[2].type, ParamType::boolean);
  EXPECT_EQ(specs[3].default_value, 0.5);
  EXPECT_EQ(specs[4].type, ParamType::integer);
}

TEST(ParamTable, SetsEachParameterByName) {
  const ParamTable<Example> t = example_table();
  const Example e = t.make({{"range", 2.5}, {"count", 42}, {"flag", 0}, {"cut", 0.125}, {"small", 200}});
  EXPECT_EQ(e.range, 2.5);
  EXPECT_EQ(e.count, 42);
  EXPECT_FALSE(e.flag);
  EXPECT_EQ(e.inner.cut, 0.125);
  EXPECT_EQ(e.small, 200);
  EXPECT_EQ(t.values(e),
            (ParamValues{{"range", 2.5}, {"count", 42}, {"flag", 0}, {"cut", 0.125}, {"small", 200}}));
  // Parameters absent from the values keep the table's defaults.
  EXPECT_EQ(t.make({{"count", 1}}).range, 0.25);
}

TEST(ParamTable, RangesMustFitTheMemberType) {
  ParamTable<Example> t;
  EXPECT_THROW(t.add<&Example::small>("small", 0, 256, "a byte"), std::logic_error);
  EXPECT_THROW(t.add<&Example::count>("count", -1, 1e10, "too wide for an int"), std::logic_error);
  EXPECT_THROW(t.add<&Example::count>("count", 0, 2.5, "not a whole bound"), std::logic_error);
  EXPECT_THROW(t.add<&Example::flag>("flag", 0, 2, "a bool is 0 or 1"), std::logic_error);
}

TEST(ParamTable, OverriddenDefaultsRangesAndRemovedParameters) {
  const ParamTable<Example> t = example_table()
                                    .with_defaults([](Example& e) { e.range = 4; })
                                    .with_range("count", 10, 20)
                                    .without("flag");
  const std::vector<ParamSpec> specs = t.specs();
  ASSERT_EQ(specs.size(), 4u);
  EXPECT_EQ(specs[0].default_value, 4);
  EXPECT_EQ(specs[1].min_value, 10);
  EXPECT_EQ(specs[1].max_value, 20);
  EXPECT_EQ(specs[2].name, "cut");
  EXPECT_EQ(example_table().specs()[0].default_value, 0.25);  // the original is unchanged
}

TEST(ParamTable, IntegersAndBooleansMustBeWholeNumbersInRange) {
  const PlannerSpec spec{"p", "P", "", example_table().specs()};
  EXPECT_NO_THROW(resolve_params(spec, {{"count", 100}, {"flag", 1}}));
  try {
    resolve_params(spec, {{"count", 2.5}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "planner 'p': parameter 'count' = 2.5 is out of range: must be an integer in [0, 100]");
  }
  EXPECT_THROW(resolve_params(spec, {{"flag", 0.5}}), Error);
  EXPECT_THROW(resolve_params(spec, {{"small", 256}}), Error);
  EXPECT_THROW(resolve_params(spec, {{"range", std::numeric_limits<double>::infinity()}}), Error);
  EXPECT_NO_THROW(resolve_params(spec, {{"range", 2.5}}));
}

TEST(ParamTable, UnknownParameterListsTheKnownOnes) {
  try {
    make_planner("aorrtc", {{"speed", 1}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "planner 'aorrtc': unknown parameter 'speed' (known: range balance_ratio cost_resamples "
                 "smoothing_passes cut_fraction max_iterations)");
  }
}

// The catalog's resolved defaults are the structs' own default members.
TEST(ParamTable, CatalogDefaultsAreTheStructDefaults) {
  EXPECT_EQ(resolve_params(find_planner("rrt-connect"), {}), rrt_connect_table().values(RrtConnectParams{}));
  EXPECT_EQ(resolve_params(find_planner("rrt-star"), {}), rrt_star_table().values(RrtStarParams{}));
  EXPECT_EQ(resolve_params(find_planner("eit-star"), {}), eit_star_table().values(EitStarParams{}));
  EXPECT_EQ(resolve_params(find_planner("aorrtc"), {}), aorrtc_table().values(AorrtcParams{}));
  EXPECT_EQ(resolve_params(find_planner("rrtx"), {}), rrtx_table().values(RrtXParams{}));
  const RrtConnectParams smoothed =
      rrt_connect_smoothed_table().make(resolve_params(find_planner("rrt-connect-smoothed"), {}));
  EXPECT_TRUE(smoothed.simplify);
  EXPECT_EQ(smoothed.simplifier.smoothing_passes, 2);
  EXPECT_FALSE(rrt_connect_table().make({}).simplify);
}

TEST(ParamTable, MakeSetsTheNamedMembers) {
  const AorrtcParams a = aorrtc_table().make(resolve_params(
      find_planner("aorrtc"),
      {{"range", 0.7}, {"cost_resamples", 12}, {"smoothing_passes", 5}, {"max_iterations", 99}}));
  EXPECT_EQ(a.range, 0.7);
  EXPECT_EQ(a.balance_ratio, AorrtcParams{}.balance_ratio);
  EXPECT_EQ(a.cost_resamples, 12);
  EXPECT_EQ(a.simplifier.smoothing_passes, 5);
  EXPECT_EQ(a.max_iterations, 99u);
  const RrtXParams x =
      rrtx_table().make(resolve_params(find_planner("rrtx"), {{"count_change_detection", 1}}));
  EXPECT_TRUE(x.count_change_detection);
}

// max_iterations has one declaration: the same spec in every planner that has it, 2D or arm.
TEST(ParamTable, MaxIterationsIsDeclaredOnce) {
  const ParamSpec* first = nullptr;
  std::vector<PlannerSpec> all = arm_planner_catalog();
  for (const PlannerSpec& s : planner_catalog())
    if (s.name.rfind("ompl:", 0) != 0 && s.name != "oracle") all.push_back(s);
  for (const PlannerSpec& s : all) {
    const ParamSpec* m = nullptr;
    for (const ParamSpec& p : s.params)
      if (p.name == "max_iterations") m = &p;
    ASSERT_NE(m, nullptr) << s.name;
    if (first == nullptr) first = m;
    EXPECT_EQ(m->doc, first->doc) << s.name;
    EXPECT_EQ(m->max_value, first->max_value) << s.name;
    EXPECT_EQ(m->type, ParamType::integer) << s.name;
  }
}

TEST(ArmPlannerCatalog, DefaultsOverrideTheSameTables) {
  const ParamValues rrt_star = resolve_params(find_arm_planner("rrt-star"), {});
  EXPECT_EQ(rrt_star.at("range"), 1.0);
  EXPECT_EQ(rrt_star.at("rewire_factor"), 0.01);
  EXPECT_EQ(rrt_star.at("informed"), 1.0);
  EXPECT_EQ(rrt_star.at("goal_bias"), RrtStarParams{}.goal_bias);
  EXPECT_NO_THROW(make_arm_planner<7>("rrt-star", {{"rewire_factor", 2e-4}}));
  EXPECT_THROW(make_planner("rrt-star", {{"rewire_factor", 2e-4}}), Error);
  EXPECT_EQ(resolve_params(find_arm_planner("aorrtc"), {}).at("range"), 1.0);
  EXPECT_EQ(resolve_params(find_arm_planner("rrt-connect-smoothed"), {}).at("smoothing_passes"), 2);
  // The arm's checker reports its own motion effort: EIT* there has no effort_resolution.
  EXPECT_EQ(resolve_params(find_arm_planner("eit-star"), {}).count("effort_resolution"), 0u);
  EXPECT_THROW(make_arm_planner<7>("eit-star", {{"effort_resolution", 1}}), Error);
  // Same names, same docs as in 2D.
  for (const PlannerSpec& arm : arm_planner_catalog()) {
    const PlannerSpec& twod = find_planner(arm.name);
    EXPECT_EQ(arm.display_name, twod.display_name);
    for (const ParamSpec& p : arm.params) {
      bool found = false;
      for (const ParamSpec& q : twod.params) found = found || (q.name == p.name && q.doc == p.doc);
      EXPECT_TRUE(found) << arm.name << " " << p.name;
    }
  }
}

TEST(ArmPlannerCatalog, UnknownPlannerIsAnErrorListingTheKnownOnes) {
  const std::string known = "(known: rrt-connect, rrt-connect-smoothed, rrt-star, eit-star, aorrtc)";
  for (const char* name : {"prm", "rrtx", "oracle", ""}) {
    try {
      make_arm_planner<7>(name, {});
      FAIL() << name;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), "unknown arm planner '" + std::string(name) + "' " + known);
    }
  }
  for (const PlannerSpec& s : arm_planner_catalog())
    EXPECT_TRUE(make_arm_planner<7>(s.name, {}) != nullptr) << s.name;
}

TEST(PlannerCatalog, UnknownParameterOfTheArmListsTheKnownOnes) {
  try {
    make_arm_planner<7>("rrt-connect", {{"smoothing_passes", 1}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("planner 'rrt-connect': unknown parameter 'smoothing_passes' (known: range "
                          "balance_ratio max_iterations)"));
  }
}

// Values remember their type: resolve_params gives each the spec's type, whatever number a
// front end wrote; integers reach integer members without passing through a double.
TEST(ParamValue, TypedByTheSpec) {
  const ParamValues v =
      resolve_params(find_planner("rrt-star"), {{"max_iterations", 250.0}, {"informed", 1.0}});
  EXPECT_EQ(v.at("max_iterations").type(), ParamType::integer);
  EXPECT_EQ(v.at("max_iterations").integer(), 250);
  EXPECT_EQ(v.at("informed").type(), ParamType::boolean);
  EXPECT_TRUE(v.at("informed").boolean());
  EXPECT_EQ(v.at("range").type(), ParamType::real);
  EXPECT_EQ(v.at("range").real(), 0.3);
  const RrtStarParams p = rrt_star_table().make(v);
  EXPECT_EQ(p.max_iterations, 250u);
  EXPECT_TRUE(p.informed);
  // A table's values carry the members' types.
  const ParamValues d = rrt_star_table().values(RrtStarParams{});
  EXPECT_EQ(d.at("max_iterations").type(), ParamType::integer);
  EXPECT_EQ(d.at("informed").type(), ParamType::boolean);
  EXPECT_EQ(d.at("goal_bias").type(), ParamType::real);
}

TEST(ParamValue, ReadsAsANumberAndRecordsAsBefore) {
  const ParamValue i(std::uint64_t{1} << 52), b(true), r(0.25);
  EXPECT_EQ(static_cast<double>(i), 4503599627370496.0);
  EXPECT_EQ(b + 0.0, 1.0);
  EXPECT_EQ(r * 2, 0.5);
  std::ostringstream os;
  os << i << " " << b << " " << r;
  EXPECT_EQ(os.str(), "4503599627370496 1 0.25");
  // JSON numbers are doubles, as recorded configurations have always held them.
  const nlohmann::json j = ParamValues{{"n", ParamValue(3)}, {"x", ParamValue(0.5)}};
  EXPECT_EQ(j.dump(), R"({"n":3.0,"x":0.5})");
  EXPECT_EQ(j.get<ParamValues>().at("n").real(), 3.0);
}

}  // namespace
}  // namespace replan
