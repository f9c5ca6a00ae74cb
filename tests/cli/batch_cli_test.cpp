// `sentinel batch` and `sentinel merge`: every case is the game it names; the results file is
// the same for any thread count and when sharded and merged; a run killed part-way resumes
// to the same file, nothing lost and nothing done twice; bad specs name the field.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const char* kBatchSpec = R"(
vary:
  k: {from: 1.1, to: 1.9, steps: 4}
  r: {from: 0, to: 0.3, steps: 3}
methods: [value, {plan: {nodes: 60, seed: 3}}]
)";

std::vector<nlohmann::json> result_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(nlohmann::json::parse(text.substr(start, end - start)));
  return lines;
}

class BatchCli : public ScratchTest {};

TEST_F(BatchCli, EveryCaseIsTheGameItNames) {
  const std::string spec = file("spec.yaml", kBatchSpec);
  const RunResult r = run({"batch", spec, "--out", path("all.jsonl")});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("everyone captured"), std::string::npos) << r.out;
  const std::vector<nlohmann::json> lines = result_lines(read_text(dir_ / "all.jsonl"));
  ASSERT_EQ(lines.size(), 1u + 24u);  // the header, then 4 × 3 points × 2 methods
  EXPECT_EQ(lines[0]["kind"], "batch");
  EXPECT_EQ(lines[0]["cases"], 24);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(lines[i]["case"], i - 1);
  // Case order: point-major (k slowest), method fastest.
  EXPECT_EQ(lines[1]["parameters"], (nlohmann::json{{"k", 1.1}, {"r", 0.0}}));
  EXPECT_EQ(lines[2]["method"], "plan");
  EXPECT_EQ(lines[24]["parameters"], (nlohmann::json{{"k", 1.9}, {"r", 0.3}}));
  for (std::size_t i : {1u, 8u, 17u, 24u}) {
    const nlohmann::json& line = lines[i];
    nlohmann::json sc = lines[0]["scenarios"][0];
    sc["pursuer"]["speed"] = line["parameters"]["k"].get<double>() * 1.0;
    sc["pursuer"]["capture_radius"] = line["parameters"]["r"];
    const std::string own = file("case.json", sc.dump());
    std::vector<std::string> args{"value", own, "--json"};
    if (line["method"] == "plan") args = {"plan", own, "--nodes", "60", "--seed", "3", "--json"};
    const RunResult game = run(args);
    ASSERT_EQ(game.status, 0) << game.describe();
    EXPECT_EQ(nlohmann::json::parse(game.out)["value"], line["value"]) << "case " << i - 1;
  }
}

TEST_F(BatchCli, ThreadsAndShardsChangeNothing) {
  const std::string spec = file("spec.yaml", kBatchSpec);
  ASSERT_EQ(run({"batch", spec, "--out", path("one.jsonl"), "--threads", "1"}).status, 0);
  ASSERT_EQ(run({"batch", spec, "--out", path("two.jsonl"), "--threads", "2"}).status, 0);
  const std::string whole = read_text(dir_ / "one.jsonl");
  EXPECT_EQ(read_text(dir_ / "two.jsonl"), whole);
  for (const char* shard : {"0/3", "1/3", "2/3"})
    ASSERT_EQ(run({"batch", spec, "--out", path(std::string("s") + shard[0] + ".jsonl"), "--shard",
                   shard})
                  .status,
              0);
  const RunResult merged = run({"merge", path("s0.jsonl"), path("s2.jsonl"), path("s1.jsonl"),
                                "--out", path("merged.jsonl")});
  ASSERT_EQ(merged.status, 0) << merged.describe();
  EXPECT_EQ(read_text(dir_ / "merged.jsonl"), whole);
  // A missing shard, or one of another sweep, is refused.
  const RunResult missing =
      run({"merge", path("s0.jsonl"), path("s1.jsonl"), "--out", path("m2.jsonl")});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("2/3"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "m2.jsonl"));
  // A shard cut short (a whole line lost, or its last line torn) is refused by name: merging
  // it would leave cases out of the sweep without a word.
  const std::string shard = read_text(dir_ / "s1.jsonl");
  ASSERT_GE(std::count(shard.begin(), shard.end(), '\n'), 2);
  const std::size_t last_line = shard.rfind('\n', shard.size() - 2) + 1;
  for (const std::string& cut :
       {shard.substr(0, last_line), shard.substr(0, last_line + (shard.size() - last_line) / 2)}) {
    write_text(dir_ / "cut.jsonl", cut);
    const RunResult truncated = run({"merge", path("s0.jsonl"), path("cut.jsonl"), path("s2.jsonl"),
                                     "--out", path("m3.jsonl")});
    EXPECT_EQ(truncated.status, 2) << truncated.describe();
    EXPECT_NE(truncated.err.find(path("cut.jsonl")), std::string::npos) << truncated.describe();
    EXPECT_FALSE(fs::exists(dir_ / "m3.jsonl"));
  }
}

TEST_F(BatchCli, AKilledRunResumesToTheSameFileNothingLostNothingTwice) {
  // Enough planning that the run is still going when it is killed (under the sanitizers,
  // which run it several times slower, a quarter of it is enough).
  const std::string spec = file("spec.yaml", R"(
vary:
  k: {from: 1.2, to: 1.8, steps: 8}
  r: {from: 0.05, to: 0.3, steps: 6}
methods: [{plan: {nodes: )" + std::to_string(150 / SENTINEL_TEST_SCALE) +
                                                 R"(, seed: 2}}]
)");
  ASSERT_EQ(run({"batch", spec, "--out", path("whole.jsonl"), "--threads", "2"}).status, 0);
  const std::string whole = read_text(dir_ / "whole.jsonl");
  const pid_t pid = start_sentinel({"batch", spec, "--out", path("part.jsonl"), "--threads", "1"});
  ASSERT_GT(pid, 0);
  // Kill it once a few chunks are in the file.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool killed = false;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = read_text(dir_ / "part.jsonl");
    if (std::count(text.begin(), text.end(), '\n') >= 18) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(killed) << "the batch never wrote 18 lines";
  const std::string partial = read_text(dir_ / "part.jsonl");
  ASSERT_LT(partial.size(), whole.size()) << "the run had finished before it was killed";
  EXPECT_EQ(whole.compare(0, partial.rfind('\n') + 1, partial, 0, partial.rfind('\n') + 1), 0)
      << "what was written is the start of the whole file";
  const RunResult resumed = run({"batch", spec, "--out", path("part.jsonl"), "--threads", "2"});
  ASSERT_EQ(resumed.status, 0) << resumed.describe();
  EXPECT_NE(resumed.err.find("resuming"), std::string::npos) << resumed.err;
  EXPECT_EQ(read_text(dir_ / "part.jsonl"), whole);
  // A torn last line (a kill in the middle of a write) is redone, not kept.
  write_text(dir_ / "torn.jsonl", whole.substr(0, whole.size() / 2));
  ASSERT_EQ(run({"batch", spec, "--out", path("torn.jsonl")}).status, 0);
  EXPECT_EQ(read_text(dir_ / "torn.jsonl"), whole);
  // Another sweep's file is not resumed into.
  const std::string other = file("other.yaml", kBatchSpec);
  const RunResult refused = run({"batch", other, "--out", path("whole.jsonl")});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("another sweep"), std::string::npos) << refused.err;
  EXPECT_EQ(read_text(dir_ / "whole.jsonl"), whole);
}

// A results file edited by hand (or by another program) is bad input naming its line, not an
// internal error: before, a line without "method" ended resume and merge with status 1.
TEST_F(BatchCli, AResultLineThatIsNotSentinelsIsNamedByItsLine) {
  const std::string spec = file("spec.yaml", kBatchSpec);
  const std::string out = path("all.jsonl");
  ASSERT_EQ(run({"batch", spec, "--out", out}).status, 0);
  const std::string text = read_text(out);
  const std::size_t first_end = text.find('\n');
  for (const std::string& line :
       {std::string("{\"case\": 0}"), std::string("[1, 2]"),
        std::string("{\"case\": 0, \"method\": \"value\", \"value\": {\"escapes\": \"x\"}}")}) {
    SCOPED_TRACE(line);
    write_text(out, text.substr(0, first_end + 1) + line + "\n");
    const RunResult r = run({"batch", spec, "--out", out});
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find("--out " + out + " line 2 = "), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("error:"), std::string::npos) << r.describe();
  }
}

TEST_F(BatchCli, BadSpecsNameTheField) {
  for (const auto& [text, field] : std::vector<std::pair<std::string, std::string>>{
           {"vary: {speed: {from: 1, to: 2, steps: 3}}", "vary.speed"},
           {"vary: {k: {from: 2, to: 1, steps: 3}}", "vary.k"},
           {"vary: {k: {from: 1.2, to: 1.2, steps: 3}}", "vary.k"},
           {"vary: {k: {from: 1, to: 2, steps: 0}}", "vary.k.steps"},
           {"vary: {k: {from: 1, to: 2}}", "vary.k.steps"},
           {"vary: {r: {from: -1, to: 2, steps: 2}}", "vary.r.from"},
           {"random: {samples: 5}", "random"},
           {"vary: {k: {from: 1, to: 2}}\nrandom: {samples: 0}", "random.samples"},
           {"methods: [best]", "methods[0]"},
           {"methods: [{plan: {nodes: 0}}]", "methods[0].plan.nodes"},
           {"scenarios: [none.yaml]", "none.yaml"},
           {"extra: 1", "extra"}}) {
    const std::string spec = file("bad.yaml", text);
    const RunResult r = run({"batch", spec, "--out", path("r.jsonl")});
    EXPECT_EQ(r.status, 2) << text << "\n" << r.describe();
    EXPECT_NE(r.err.find(field), std::string::npos) << text << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "r.jsonl")) << text;
  }
  const std::string spec = file("spec.yaml", kBatchSpec);
  for (const char* shard : {"2/2", "1/0", "x/2", "3"}) {
    const RunResult r = run({"batch", spec, "--out", path("r.jsonl"), "--shard", shard});
    EXPECT_EQ(r.status, 2) << shard;
    EXPECT_EQ(r.err.rfind(std::string("sentinel: --shard = ") + shard, 0), 0u) << r.err;
  }
  // Random sampling is seeded: the same seed, the same points.
  const std::string sampled = file("random.yaml", R"(
vary: {k: {from: 1.1, to: 2}, r: {from: 0, to: 0.4}}
random: {samples: 6, seed: 11}
)");
  ASSERT_EQ(run({"batch", sampled, "--out", path("a.jsonl")}).status, 0);
  ASSERT_EQ(run({"batch", sampled, "--out", path("b.jsonl")}).status, 0);
  EXPECT_EQ(read_text(dir_ / "a.jsonl"), read_text(dir_ / "b.jsonl"));
  EXPECT_EQ(result_lines(read_text(dir_ / "a.jsonl")).size(), 7u);
}

}  // namespace
