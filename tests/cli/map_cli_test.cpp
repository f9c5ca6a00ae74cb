// `sentinel map` end to end: a cell of the map is what `sentinel value` (or `sentinel plan`
// with the same seed) says of that cell's scenario; CSV and JSON hold every cell; the figure is
// written; bad flags name themselves.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const char* kSlowPursuer = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [3.5, 2.5], speed: 1.25}
evaders:
  speed: 1.0
  positions: [[0.0, 4.0], [0.0, 1.0]]
)";

class MapCli : public ScratchTest {
 protected:
  nlohmann::json run_json(const std::vector<std::string>& args) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 0) << r.describe();
    return nlohmann::json::parse(r.out);
  }
  /// The map's scenario with the varied start moved to `start`, as a scenario file.
  std::string cell_scenario(const nlohmann::json& map, const nlohmann::json& start,
                            const std::string& name) {
    nlohmann::json sc = map["scenario"];
    if (map["map"]["vary"] == "pursuer")
      sc["pursuer"]["position"] = start;
    else
      sc["evaders"]["positions"][map["map"]["evader"].get<int>()] = start;
    return file(name, sc.dump());
  }
};

TEST_F(MapCli, ACellIsWhatSentinelValueSaysOfItsScenario) {
  const std::string sc = file("slow.yaml", kSlowPursuer);
  const nlohmann::json map = run_json({"map", sc, "--grid", "6x5", "--json"});
  ASSERT_EQ(map["format"], "sentinel/2");
  ASSERT_EQ(map["kind"], "map");
  const auto& cells = map["map"]["cells"];
  ASSERT_EQ(cells.size(), 30u);
  int escapes = 0;
  for (std::size_t k : {0u, 7u, 14u, 22u, 29u}) {
    const std::string own = cell_scenario(map, cells[k]["at"], "cell.json");
    const nlohmann::json value = run_json({"value", own, "--json"});
    EXPECT_EQ(cells[k]["value"], value["value"]) << "cell " << k;
    escapes += cells[k]["value"]["escapes"].get<int>() > 0;
  }
  EXPECT_GT(escapes, 0) << "the cells checked should include an escape";
  // An evader's start varied the same way.
  const nlohmann::json evader_map =
      run_json({"map", sc, "--vary", "evader:0", "--grid", "4", "--json"});
  const auto& cell = evader_map["map"]["cells"][5];
  const nlohmann::json value =
      run_json({"value", cell_scenario(evader_map, cell["at"], "e.json"), "--json"});
  EXPECT_EQ(cell["value"], value["value"]);
}

TEST_F(MapCli, AParameterCellIsWhatSentinelValueSaysWithThoseParameters) {
  const nlohmann::json map =
      run_json({"map", "--vary", "k=1.1:1.7,r=0:0.3", "--grid", "4x3", "--json"});
  ASSERT_EQ(map["map"]["cells"].size(), 12u);
  for (std::size_t k : {0u, 5u, 11u}) {
    const auto& cell = map["map"]["cells"][k];
    nlohmann::json sc = map["scenario"];
    sc["pursuer"]["speed"] = cell["at"][0].get<double>() * sc["evaders"]["speed"].get<double>();
    sc["pursuer"]["capture_radius"] = cell["at"][1];
    const nlohmann::json value = run_json({"value", file("cell.json", sc.dump()), "--json"});
    EXPECT_EQ(cell["value"], value["value"]) << "cell " << k;
  }
  EXPECT_EQ(map["map"]["cells"][11]["at"], nlohmann::json::array({1.7, 0.3}));
  // One parameter, and its figure.
  const RunResult one = run({"map", "--vary", "r=0:0.4", "--grid", "9", "--figure", path("r.svg")});
  ASSERT_EQ(one.status, 0) << one.describe();
  EXPECT_NE(one.out.find("over 9 x 1 cells"), std::string::npos) << one.out;
  EXPECT_NE(read_text(dir_ / "r.svg").find("<svg"), std::string::npos);
}

TEST_F(MapCli, PlanCellsAreWhatSentinelPlanSaysWithTheSameSeed) {
  const std::string sc = file("slow.yaml", kSlowPursuer);
  const nlohmann::json map = run_json(
      {"map", sc, "--grid", "3x2", "--method", "plan", "--nodes", "40", "--seed", "5", "--json"});
  for (std::size_t k : {0u, 4u}) {
    const auto& cell = map["map"]["cells"][k];
    const nlohmann::json planned = run_json({"plan", cell_scenario(map, cell["at"], "cell.json"),
                                             "--nodes", "40", "--seed", "5", "--json"});
    EXPECT_EQ(cell["value"], planned["value"]) << "cell " << k;
  }
}

TEST_F(MapCli, CsvJsonAndTheFigureHoldEveryCell) {
  const RunResult r =
      run({"map", "--grid", "5x4", "--out", path("m.csv"), "--figure", path("m.png")});
  ASSERT_EQ(r.status, 0) << r.describe();
  const std::string csv = read_text(dir_ / "m.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21) << csv;
  EXPECT_EQ(csv.rfind("column,row,x,y,escapes,distance,invalid\n", 0), 0u);
  EXPECT_EQ(read_text(dir_ / "m.png").substr(1, 3), "PNG");
  const RunResult text = run({"map", "--grid", "5x4"});
  ASSERT_EQ(text.status, 0) << text.describe();
  EXPECT_NE(text.out.find("everyone captured from 20 of 20 starts"), std::string::npos) << text.out;
  // `sentinel plot` draws a saved map as its feasibility figure.
  ASSERT_EQ(run({"map", "--grid", "5x4", "--out", path("m.json")}).status, 0);
  const RunResult plot = run({"plot", path("m.json"), "-o", path("again.svg")});
  EXPECT_EQ(plot.status, 0) << plot.describe();
  EXPECT_NE(plot.out.find("feasibility figure"), std::string::npos);
}

TEST_F(MapCli, BadFlagsNameThemselvesAndWriteNothing) {
  for (const auto& [args, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--grid", "1"}, "--grid = 1"},
           {{"--grid", "3x"}, "--grid = 3x"},
           {{"--grid", "1001x5"}, "--grid = 1001x5"},
           {{"--vary", "speed"}, "--vary = speed"},
           {{"--vary", "evader:7"}, "--vary = 7"},
           {{"--vary", "k=0.5:2"}, "--vary k = 0.5:2"},
           {{"--vary", "k=2:1"}, "--vary k = 2:1"},
           {{"--vary", "r=-1:1"}, "--vary r = -1:1"},
           {{"--vary", "r=x:1"}, "--vary r = x"},
           {{"--vary", "k=1:2,k=1:3"}, "--vary = k"},
           {{"--vary", "k=1:2", "--grid", "4x4"}, "--grid = 4x4"},
           {{"--method", "best"}, "--method = best"},
           {{"--nodes", "50"}, "--nodes = 50"},
           {{"--method", "plan", "--nodes", "-1"}, "--nodes = -1"},
           {{"--threads", "x"}, "--threads = x"},
           {{"--out", "m.txt"}, "--out = m.txt"},
           {{"--figure", "m.bmp"}, "--figure = m.bmp"}}) {
    std::vector<std::string> all{"map"};
    all.insert(all.end(), args.begin(), args.end());
    const RunResult r = run(all);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.rfind("sentinel: " + flag, 0), 0u) << r.describe();
    EXPECT_EQ(files(), std::vector<std::string>{});
  }
}

}  // namespace
