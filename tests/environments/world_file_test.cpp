#include "replan/environments/world_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/builtin_worlds.hpp"

namespace replan {
namespace {

using testing::HasSubstr;

void expect_same_world(const World& got, const World& want) {
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.bounds, want.bounds);
  EXPECT_EQ(got.start, want.start);
  EXPECT_EQ(got.goal, want.goal);
  EXPECT_EQ(got.sensor_range, want.sensor_range);
  ASSERT_EQ(got.obstacles.size(), want.obstacles.size());
  for (std::size_t i = 0; i < got.obstacles.size(); ++i) {
    EXPECT_EQ(got.obstacles[i].box, want.obstacles[i].box) << "obstacle " << i;
    EXPECT_EQ(got.obstacles[i].velocity, want.obstacles[i].velocity) << "obstacle " << i;
  }
}

World round_trip(const World& w) { return parse_world_toml(world_to_toml(w), "round-trip.toml"); }

TEST(WorldFile, BuiltinWorldsRoundTripExactly) {
  std::vector<World> worlds{wall_gap(), double_enclosure()};
  for (std::uint64_t seed = 1; seed <= 50; ++seed) worlds.push_back(random_rectangles(seed));
  for (const World& w : worlds) {
    SCOPED_TRACE(w.name + " seed " + std::to_string(w.seed));
    expect_same_world(round_trip(w), w);
  }
}

TEST(WorldFile, AwkwardDoublesAndVelocitiesRoundTrip) {
  World w;
  w.name = "awkward";
  w.bounds = {{-123456.789125, -1.0 / 3.0}, {kWorldMaxCoordinate, 2.0 / 3.0}};
  w.start = {0.1 + 0.2, 0.0};
  w.goal = {999999.9999999999, -1e-7};
  w.sensor_range = 0x1p-19;
  w.obstacles.push_back({{{1.0 / 7.0, 0.1}, {0.5, 0.6}}, {0.1, -0.05}});
  w.obstacles.push_back({{{-5.0, -0.3}, {-4.0, 0.3}}, {0.0, 9.999999999999999e-21}});
  w.obstacles.push_back({{{2.0, -0.3}, {3.0, 0.3}}, {}});
  const World back = round_trip(w);
  expect_same_world(back, w);
  EXPECT_FALSE(back.obstacles[0].is_static());
  EXPECT_FALSE(back.obstacles[1].is_static());
  EXPECT_TRUE(back.obstacles[2].is_static());
}

TEST(WorldFile, RepositoryWorldFilesLoadAndRoundTrip) {
  const std::filesystem::path dir = std::filesystem::path(REPLAN_SOURCE_DIR) / "worlds";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    const World w = load_world_file(entry.path().string());
    expect_same_world(round_trip(w), w);
  }
  EXPECT_GT(files, 0);
}

TEST(WorldFile, LoadFromDiskNamesThePath) {
  const std::string path = ::testing::TempDir() + "replan_world_file_test.toml";
  write_file_atomically(path, world_to_toml(double_enclosure()));
  expect_same_world(load_world_file(path), double_enclosure());
  write_file_atomically(path, "start = [0.0]\n");
  EXPECT_THAT([&] { load_world_file(path); }, testing::ThrowsMessage<Error>(HasSubstr("'" + path + "'")));
  std::filesystem::remove(path);
  EXPECT_THAT([&] { load_world_file(path); }, testing::ThrowsMessage<Error>(HasSubstr(path)));
}

// A valid world (a wall from y = -0.5 to the top, passable below it), edited one line at a
// time for the error cases.
const std::string kValid =
    "name = \"t\"\n"
    "bounds = { lo = [-1.0, -1.0], hi = [1.0, 1.0] }\n"
    "start = [-0.5, 0.0]\n"
    "goal = [0.5, 0.0]\n"
    "sensor_range = 0.1\n"
    "\n"
    "[[rectangles]]\n"
    "lo = [-0.1, -0.5]\n"
    "hi = [0.1, 1.0]\n";

std::string edit(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: no '" + from + "' in kValid");
  return s.replace(at, from.size(), to);
}

// Parses `text` as file `file` and returns the Error message ("" if none was thrown).
std::string error_of(const std::string& text, const std::string& file) {
  try {
    parse_world_toml(text, file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WorldFile, ValidBaseParses) {
  const World w = parse_world_toml(kValid, "base.toml");
  EXPECT_EQ(w.name, "t");
  EXPECT_EQ(w.start, (Vec2{-0.5, 0.0}));
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_TRUE(w.obstacles[0].is_static());
  // Integers are accepted where numbers are expected.
  EXPECT_EQ(parse_world_toml(edit("sensor_range = 0.1", "sensor_range = 1"), "int.toml").sensor_range, 1.0);
  // Without a name, the world is named after its file (the stem).
  EXPECT_EQ(parse_world_toml(edit("name = \"t\"\n", ""), "anon.toml").name, "anon");
}

struct BadCase {
  const char* file;
  std::string text;
  const char* field;    // must appear in the message, quoted
  const char* problem;  // and so must this
};

TEST(WorldFile, ErrorsNameFileAndField) {
  const BadCase cases[] = {
      {"missing-start.toml", edit("start = [-0.5, 0.0]\n", ""), "start", "missing"},
      {"start-3.toml", edit("start = [-0.5, 0.0]", "start = [-0.5, 0.0, 0.0]"), "start", "two numbers"},
      {"start-scalar.toml", edit("start = [-0.5, 0.0]", "start = -0.5"), "start", "two numbers"},
      {"string-range.toml", edit("sensor_range = 0.1", "sensor_range = \"0.1\""), "sensor_range", "number"},
      {"string-coord.toml", edit("goal = [0.5, 0.0]", "goal = [0.5, \"0\"]"), "goal[1]", "number"},
      {"bool-coord.toml", edit("lo = [-0.1, -0.5]", "lo = [true, -0.5]"), "rectangles[0].lo[0]", "number"},
      {"flat.toml", edit("hi = [0.1, 1.0]", "hi = [0.1, -0.5]"), "rectangles[0]", "'hi' must exceed 'lo'"},
      {"inverted.toml", edit("hi = [0.1, 1.0]", "hi = [-0.2, 1.0]"), "rectangles[0]",
       "'hi' must exceed 'lo'"},
      {"bad-bounds.toml", edit("hi = [1.0, 1.0]", "hi = [-1.0, 1.0]"), "bounds", "'hi' must exceed 'lo'"},
      {"typo.toml", edit("sensor_range", "sensor_rnage"), "sensor_rnage", "unknown key"},
      {"typo-obstacle.toml", edit("hi = [0.1, 1.0]\n", "hi = [0.1, 1.0]\ncolour = 1\n"),
       "rectangles[0].colour", "unknown key"},
      {"bad-velocity.toml", edit("hi = [0.1, 1.0]\n", "hi = [0.1, 1.0]\nvelocity = [1.0]\n"),
       "rectangles[0].velocity", "two numbers"},
      {"name-number.toml", edit("name = \"t\"", "name = 3"), "name", "string"},
      {"obstacles-table.toml", edit("[[rectangles]]", "[rectangles]"), "rectangles", "array"},
      {"start-inside.toml", edit("start = [-0.5, 0.0]", "start = [0.0, 0.0]"), "start", "inside rectangles["},
      {"start-on-edge.toml", edit("start = [-0.5, 0.0]", "start = [-0.1, 0.0]"), "start",
       "inside rectangles["},
      {"goal-inside.toml", edit("goal = [0.5, 0.0]", "goal = [0.1, -0.5]"), "goal", "inside rectangles["},
      {"goal-outside.toml", edit("goal = [0.5, 0.0]", "goal = [1.5, 0.0]"), "goal", "outside the bounds"},
      {"start-outside.toml", edit("start = [-0.5, 0.0]", "start = [-0.5, -1.0625]"), "start",
       "outside the bounds"},
      {"unreachable.toml", edit("lo = [-0.1, -0.5]", "lo = [-0.1, -1.0]"), "goal", "unreachable"},
      {"zero-range.toml", edit("sensor_range = 0.1", "sensor_range = 0.0"), "sensor_range", "positive"},
      {"negative-range.toml", edit("sensor_range = 0.1", "sensor_range = -0.1"), "sensor_range", "positive"},
      {"inf-range.toml", edit("sensor_range = 0.1", "sensor_range = inf"), "sensor_range", "finite"},
      {"bounds-velocity.toml", edit("hi = [1.0, 1.0] }", "hi = [1.0, 1.0], velocity = [1.0, 0.0] }"),
       "bounds.velocity", "unknown key"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string message = error_of(c.text, c.file);
    EXPECT_THAT(message, HasSubstr("'" + std::string(c.file) + "'"));
    EXPECT_THAT(message, HasSubstr("field '" + std::string(c.field) + "'"));
    EXPECT_THAT(message, HasSubstr(c.problem));
  }
}

// Names with TOML's special characters survive export and reload.
TEST(WorldFile, NamesAreEscaped) {
  for (const std::string name : {"a\"b", "C:\\worlds\\x", "tab\there", "plain"}) {
    World w = wall_gap();
    w.name = name;
    EXPECT_EQ(round_trip(w).name, name);
  }
}

// A file without a name is named after its file, not its whole path.
TEST(WorldFile, DefaultNameIsTheFileStem) {
  World w = wall_gap();
  std::string text = world_to_toml(w);
  text.erase(text.find("name = "), text.find('\n', text.find("name = ")) - text.find("name = ") + 1);
  EXPECT_EQ(parse_world_toml(text, "some/dir/my-world.toml").name, "my-world");
}

// Worlds built in code go through the same checks as files: a zero-thickness box is rejected.
TEST(WorldFile, ValidateRejectsEmptyBoxes) {
  World w = wall_gap();
  w.obstacles.push_back({{{0.5, -1.0}, {0.5, 1.0}}, {}});
  try {
    validate_world(w, "world 'code'");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'rectangles[2]'"));
  }
}

TEST(WorldFile, MalformedTomlNamesFileAndLine) {
  const std::string message =
      error_of(edit("start = [-0.5, 0.0]", "start = = [-0.5, 0.0]"), "malformed.toml");
  EXPECT_THAT(message, HasSubstr("'malformed.toml'"));
  EXPECT_THAT(message, HasSubstr("line 3"));
  EXPECT_THAT(error_of(edit("sensor_range = 0.1", "sensor_range = 0.1 0.2"), "two.toml"),
              HasSubstr("line 5"));
}

TEST(WorldFile, ValidateWorldUsesContext) {
  World w = wall_gap();
  w.sensor_range = -1.0;
  try {
    validate_world(w, "generated world 'x'");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("generated world 'x': field 'sensor_range'"));
  }
}

// Numbers in range that would break the planners' arithmetic (squared distances of 1e154
// overflow; OMPL fails on bounds of 1e-300): a world keeps to the scale of world_file.hpp.
TEST(WorldFile, ScaleLimitsNameTheField) {
  const BadCase cases[] = {
      {"huge.toml",
       edit("bounds = { lo = [-1.0, -1.0], hi = [1.0, 1.0] }",
            "bounds = { lo = [-1e154, -1.0], hi = [1e154, 1.0] }"),
       "bounds.lo[0]", "must be in [-1e+06, 1e+06] (got -1e+154)"},
      {"max.toml", edit("hi = [1.0, 1.0] }", "hi = [1.0, 1e308] }"), "bounds.hi[1]", "(got 1e+308)"},
      {"tiny.toml",
       "bounds = { lo = [0.0, 0.0], hi = [1e-300, 1e-300] }\nstart = [0.0, 0.0]\ngoal = [1e-300, 1e-300]\n"
       "sensor_range = 1e-300\n",
       "bounds", "must extend at least 1e-06 on axis 0 (got 1e-300)"},
      {"thin.toml", edit("hi = [0.1, 1.0]", "hi = [-0.0999999999, 1.0]"), "rectangles[0]",
       "must extend at least 1e-06 on axis 0"},
      {"far-box.toml", edit("lo = [-0.1, -0.5]", "lo = [-2e6, -0.5]"), "rectangles[0].lo[0]", "(got -2e+06)"},
      {"far-start.toml", edit("start = [-0.5, 0.0]", "start = [-0.5, 1e7]"), "start[1]", "(got 1e+07)"},
      {"far-goal.toml", edit("goal = [0.5, 0.0]", "goal = [-3e6, 0.0]"), "goal[0]", "(got -3e+06)"},
      {"wide-range.toml", edit("sensor_range = 0.1", "sensor_range = 1e300"), "sensor_range",
       "must be a positive number in [1e-06, 1e+07] (got 1e+300)"},
      {"fast.toml", edit("hi = [0.1, 1.0]\n", "hi = [0.1, 1.0]\nvelocity = [0.0, -2e6]\n"),
       "rectangles[0].velocity[1]", "must be in [-1e+06, 1e+06] (got -2e+06)"},
      {"nan.toml", edit("start = [-0.5, 0.0]", "start = [nan, 0.0]"), "start[0]", "finite"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string message = error_of(c.text, c.file);
    EXPECT_THAT(message, HasSubstr("world file '" + std::string(c.file) + "': field '" + c.field + "': "));
    EXPECT_THAT(message, HasSubstr(c.problem));
  }
  // The limits themselves are in range: the largest and the smallest world load.
  const World big = parse_world_toml(
      "bounds = { lo = [-1e6, -1e6], hi = [1e6, 1e6] }\nstart = [-1e6, -1e6]\ngoal = [1e6, 1e6]\n"
      "sensor_range = 1e7\n[[rectangles]]\nlo = [-1.0, -1e6]\nhi = [1.0, 0.0]\nvelocity = [1e6, -1e6]\n",
      "big.toml");
  EXPECT_EQ(big.bounds.hi[0], kWorldMaxCoordinate);
  EXPECT_EQ(big.sensor_range, kWorldMaxSensorRange);
  const World small = parse_world_toml(
      "bounds = { lo = [5.0, 5.0], hi = [5.000001, 5.000001] }\nstart = [5.0, 5.0]\n"
      "goal = [5.000001, 5.000001]\nsensor_range = 1e-6\n",
      "small.toml");
  EXPECT_EQ(small.sensor_range, kWorldMinSensorRange);
  // Worlds built in code meet the same limits (World.from_arrays in Python too).
  World w = wall_gap();
  w.goal = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_THAT([&] { validate_world(w, "world from arrays"); },
              testing::ThrowsMessage<Error>(HasSubstr("world from arrays: field 'goal[0]': must be in")));
}

// Devices and FIFOs are refused at once (never read until memory runs out, never waited on).
TEST(WorldFile, DevicesAndFifosAreRefused) {
  EXPECT_THAT([] { load_world_file("/dev/zero"); },
              testing::ThrowsMessage<Error>(HasSubstr("cannot read '/dev/zero': not a regular file")));
  const std::string fifo = ::testing::TempDir() + "replan_world_file_test_fifo.toml";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { load_world_file(fifo); },
              testing::ThrowsMessage<Error>(HasSubstr("cannot read '" + fifo + "': not a regular file")));
  std::filesystem::remove(fifo);
}

// toml++ recurses per dotted-key part and per header part: such files are refused, with the
// line, before it parses them. Keys at the limit still parse (and fail as unknown keys).
TEST(WorldFile, DeepKeysAndNestingAreRefusedBeforeParsing) {
  auto parts = [](std::size_t n, const char* part) {
    std::string k = part;
    for (std::size_t i = 1; i < n; ++i) k.append(".").append(part);
    return k;
  };
  EXPECT_EQ(error_of(kValid + parts(50000, "a") + " = 1\n", "key.toml"),
            "world file 'key.toml': line 10: a dotted key of more than 64 parts");
  EXPECT_EQ(error_of("[" + parts(100000, "t") + "]\n", "header.toml"),
            "world file 'header.toml': line 1: a table header of more than 64 parts");
  EXPECT_EQ(error_of("x = " + std::string(100000, '[') + std::string(100000, ']') + "\n", "arrays.toml"),
            "world file 'arrays.toml': line 1: arrays and inline tables nested more than 64 deep");
  EXPECT_EQ(error_of(
                "x = { y = " +
                    [] {
                      std::string t;
                      for (int i = 0; i < 70; ++i) t += "{ a = ";
                      return t + "1" + std::string(70, '}');
                    }() +
                    " }\n",
                "inline.toml"),
            "world file 'inline.toml': line 1: arrays and inline tables nested more than 64 deep");
  EXPECT_EQ(error_of("x = \"" + std::string(std::size_t{1} << 20, 'a') + "\"\n", "long.toml"),
            "world file 'long.toml': line 1: a line of 1048582 bytes is longer than the 1048576 allowed");
  EXPECT_EQ(error_of(parts(64, "a") + " = 1\n", "ok.toml"), "world file 'ok.toml': field 'a': unknown key");
  // Dots and brackets inside strings, comments and multi-line strings are neither keys nor nesting.
  EXPECT_EQ(error_of(edit("name = \"t\"", "name = \"" + parts(100, "n") + std::string(100, '[') + "\" # " +
                                              parts(100, "c") + std::string(100, '{')),
                     "strings.toml"),
            "");
  EXPECT_EQ(error_of(edit("name = \"t\"", "name = '''\n" + parts(100, "n") + "\n[[[['''"), "multi.toml"), "");
  EXPECT_EQ(
      error_of(edit("name = \"t\"", "name = \"\"\"\n" + parts(100, "n") + "\\\"\"\"\"\""), "basic.toml"), "");
}

// Every message is one line: a quoted key holding a newline is echoed escaped.
TEST(WorldFile, ErrorsStayOnOneLine) {
  const std::string message = error_of("\"a\\nb\" = 1\n" + kValid, "newline.toml");
  EXPECT_EQ(message, "world file 'newline.toml': field 'a\\nb': unknown key");
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace replan
