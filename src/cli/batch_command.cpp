// `sentinel batch SPEC --out RESULTS.jsonl [--threads T] [--shard I/N]`: a resumable sweep,
// one JSON line per case; `sentinel merge SHARD.jsonl... --out RESULTS.jsonl`: the shards of a
// job array put back together, identical to the file one unsharded run writes.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "flags.hpp"
#include "interrupt.hpp"
#include "outputs.hpp"
#include "progress.hpp"
#include "sentinel/batch.hpp"
#include "sentinel/cluster.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

namespace fs = std::filesystem;

/// Cases a process computes at a time (and the results file grows by): see kCellsPerChunk.
constexpr std::size_t kCasesPerChunk = 16;

BatchShard parse_shard(const std::string& text) {
  const std::string rule = "must be I/N with 0 <= I < N, e.g. 0/4 (the I-th of N shards)";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard", text, rule);
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  for (const std::string& part : {a, b})
    if (part.empty() || part.size() > 6 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--shard", text, rule);
  BatchShard s{std::stoul(a), std::stoul(b)};
  if (s.count == 0 || s.index >= s.count) throw InputError("--shard", text, rule);
  return s;
}

BatchResults read_results(const std::string& path, const std::string& flag) {
  return read_batch_results(read_file_text(path, flag), flag + " " + path);
}

/// Per method: cases, share with everyone captured, median closest capture distance.
std::string summary_table(const std::vector<BatchLine>& lines) {
  std::map<std::string, std::vector<double>> distances;
  std::map<std::string, std::size_t> cases, captured;
  for (const BatchLine& line : lines) {
    std::string method = line.method;
    if (method == "plan")
      method +=
          " (" + std::to_string(line.nodes) + " nodes, seed " + std::to_string(line.seed) + ")";
    ++cases[method];
    if (line.value && line.value->escapes == 0) {
      ++captured[method];
      distances[method].push_back(line.value->distance);
    }
  }
  Table table({"method", "cases", "everyone captured", "median distance (m)"});
  for (const auto& [method, n] : cases) {
    std::vector<double>& d = distances[method];
    std::string median = "-";
    if (!d.empty()) {
      std::sort(d.begin(), d.end());
      median =
          fixed(d.size() % 2 ? d[d.size() / 2] : 0.5 * (d[d.size() / 2 - 1] + d[d.size() / 2]), 5);
    }
    table.add({method, std::to_string(n), fixed(100.0 * captured[method] / n, 1) + "%", median});
  }
  std::ostringstream out;
  table.print(out);
  return out.str();
}

struct BatchArguments {
  std::string spec, out, threads, shard;
};

int run_batch(const BatchArguments& o) {
  const std::optional<BatchShard> shard =
      o.shard.empty() ? std::nullopt : std::optional<BatchShard>(parse_shard(o.shard));
  const std::size_t threads = o.threads.empty() ? 0 : parse_threads(o.threads);
  if (o.out.empty() || o.out == "-")
    throw InputError("--out", o.out.empty() ? "missing" : o.out,
                     "give the results file (JSON lines); a run resumes from it");
  const BatchSpec spec = parse_batch_spec(read_file_text(o.spec, "spec"), o.spec,
                                          fs::path(o.spec).parent_path().string());
  // The results file is appended to and rewritten: it must be none of the files read.
  std::vector<NamedPath> inputs{{"spec", o.spec}};
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i)
    inputs.push_back({"scenarios[" + std::to_string(i) + "]", spec.scenarios[i].path});
  refuse_outputs_over_inputs({{"--out", o.out}}, inputs);
  const nlohmann::json header = batch_header(spec, shard);
  const std::vector<std::size_t> cases = owned_cases(spec.case_count(), shard);

  // Resume: a results file of this very sweep continues after its last complete line. Under
  // mpirun the root alone reads and writes it, and tells the others where to start.
  Cluster& cluster = Cluster::current();
  std::size_t done = 0;
  std::vector<BatchLine> lines;
  std::error_code error;
  if (!cluster.root()) {
    // Nothing to read: the root's file decides.
  } else if (fs::exists(o.out, error)) {
    if (fs::is_directory(o.out, error)) throw InputError("--out", o.out, "is a directory");
    BatchResults existing = read_results(o.out, "--out");
    if (existing.header != header)
      throw InputError("--out", o.out,
                       "holds the results of another sweep (spec, scenarios or shard differ); "
                       "remove it or give another file");
    for (BatchLine& line : existing.lines) {
      if (done >= cases.size() || line.case_index != cases[done]) break;
      lines.push_back(std::move(line));
      ++done;
    }
    // Drop a torn last line (and anything after the last line that fits the sequence).
    std::string kept = header.dump() + "\n";
    for (const BatchLine& line : lines) kept += line.text + "\n";
    std::ofstream rewrite(o.out, std::ios::binary | std::ios::trunc);
    rewrite << kept;
    if (!rewrite) throw InputError("--out", o.out, "cannot be written");
  } else {
    const fs::path parent = fs::path(o.out).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, error))
      throw InputError("--out", o.out,
                       "cannot be written: directory " + parent.string() + " does not exist");
    std::ofstream create(o.out, std::ios::binary);
    create << header.dump() << "\n";
    if (!create) throw InputError("--out", o.out, "cannot be written");
  }
  done = cluster.start(done);
  if (cluster.root() && done > 0 && done < cases.size())
    std::cerr << "sentinel: resuming " << o.out << " after " << done << " of " << cases.size()
              << " cases\n";

  // Cases run in parallel in fixed chunks, and each chunk is appended in case order once all
  // of it is done: the file is the same for any thread or process count, and a killed run
  // leaves a prefix of complete lines (at worst one torn line, which the resume drops).
  std::ofstream out;
  if (cluster.root()) out.open(o.out, std::ios::binary | std::ios::app);
  ProgressLine progress(cases.size(), "cases", done, cluster.root());
  bool stopped = false;
  const Cluster::Share share = cluster.run_cases(
      done, cases.size(), kCasesPerChunk, threads,
      [&](std::size_t k) {
        std::string line = run_batch_case(spec, cases[k], interrupted()).dump();
        // A case the signal may have cut short is left to the resumed run.
        return was_interrupted() ? std::string() : line;
      },
      [&](std::size_t begin, std::vector<std::string>& results) {
        if (stopped) return;
        for (const std::string& r : results) {
          if (r.empty()) {  // the rest of the sweep is computed again when it is resumed
            stopped = true;
            break;
          }
          out << r << "\n";
          lines.push_back(read_batch_line(nlohmann::json::parse(r), "case", r));
        }
        out.flush();
        if (!out) throw InputError("--out", o.out, "cannot be written (is the disk full?)");
        progress.update(begin + results.size());
      },
      interrupted());
  if (!cluster.root()) return 0;
  progress.clear();
  if (was_interrupted()) {
    std::cerr << "sentinel: " << o.out << " holds " << lines.size() << " of " << cases.size()
              << " cases; run the same command again to resume\n";
    return interrupted_status();
  }
  std::cout << "batch: " << cases.size() << " cases" << (shard ? " in shard " + o.shard : "")
            << " in " << o.out << "\n"
            << processes_line(share) << "\n"
            << summary_table(lines);
  std::size_t time_limited = 0;
  for (const BatchLine& line : lines) time_limited += line.time_limited > 0;
  if (time_limited > 0)
    print_warnings({std::to_string(time_limited) + " of " + std::to_string(lines.size()) +
                    " cases ended at the time limit with an evader still free (their lines say "
                    "\"time_limited\"): those escapes are the clock's; give the scenarios a "
                    "longer simulation.time_limit (docs/model.md §2)"});
  return 0;
}

struct MergeArguments {
  std::vector<std::string> shards;
  std::string out;
};

int run_merge(const MergeArguments& o) {
  std::vector<NamedPath> inputs;
  for (const std::string& path : o.shards) inputs.push_back({"shard", path});
  refuse_outputs_over_inputs({{"--out", o.out}}, inputs);
  if (o.out.empty()) throw InputError("--out", "missing", "give the merged results file");
  std::optional<nlohmann::json> whole;  // the header of the unsharded run
  std::size_t count = 0;
  std::map<std::size_t, std::string> cases;
  std::vector<bool> seen;
  for (const std::string& path : o.shards) {
    const BatchResults file = read_results(path, "shard");
    if (!file.shard) throw InputError("shard", path, "is not a shard (it was run without --shard)");
    const std::size_t index = file.shard->index, shards = file.shard->count;
    nlohmann::json header = file.header;
    header["shard"] = nullptr;
    if (!whole) {
      whole = header;
      count = shards;
      seen.assign(count, false);
    } else if (header != *whole || shards != count) {
      throw InputError("shard", path, "belongs to another sweep than " + o.shards.front());
    }
    if (seen[index]) throw InputError("shard", path, "repeats shard " + std::to_string(index));
    seen[index] = true;
    const std::size_t expected = owned_cases(file.cases, BatchShard{index, shards}).size();
    if (file.lines.size() != expected)
      throw InputError("shard", path,
                       "is incomplete: " + std::to_string(file.lines.size()) + " of " +
                           std::to_string(expected) + " cases (resume it with sentinel batch)");
    for (const BatchLine& line : file.lines) cases[line.case_index] = line.text;
  }
  for (std::size_t i = 0; i < count; ++i)
    if (!seen[i])
      throw InputError("shard", std::to_string(i) + "/" + std::to_string(count),
                       "is missing: give every shard of the sweep");
  std::string text = whole->dump() + "\n";
  for (const auto& [index, line] : cases) text += line + "\n";
  Outputs outputs;
  outputs.claim("--out", o.out);
  outputs.set_text("--out", text);
  outputs.commit();
  std::cout << "merge: " << cases.size() << " cases from " << count << " shards into " << o.out
            << "\n";
  return 0;
}

}  // namespace

void register_batch_commands(CLI::App& app) {
  static BatchArguments b;
  auto* batch = app.add_subcommand(
      "batch", "Run a sweep described by a spec file, one JSON line per case (docs/maps.md)");
  batch->add_option("spec", b.spec, "Batch spec (YAML or JSON)")->required();
  batch
      ->add_option("--out", b.out,
                   "Results file (JSON lines); an existing one of the same sweep is resumed")
      ->required();
  batch->add_option("--threads", b.threads, "Threads (0: every core; the results are the same)");
  batch->add_option("--shard", b.shard,
                    "Run only shard I of N (cases with index mod N = I), e.g. 0/4, for job arrays");
  add_command(batch, [] { return run_batch(b); });

  static MergeArguments m;
  auto* merge = app.add_subcommand(
      "merge", "Put the shards of a sweep back together, as one unsharded run writes it");
  merge->add_option("shards", m.shards, "Every shard's results file")->required();
  merge->add_option("--out", m.out, "The merged results file")->required();
  add_command(merge, [] { return run_merge(m); });
}

}  // namespace sentinel::cli
