// A closed-loop run as JSON, kind "run" (docs/json.md "Closed-loop runs").
#include <cmath>

#include "sentinel/closed_loop.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {

nlohmann::json closed_loop_settings_to_json(const ClosedLoopSettings& s) {
  const auto robot = [](const RobotLimits& r) {
    return nlohmann::json{{"diameter", r.diameter},
                          {"max_speed", r.max_speed},
                          {"max_turn_rate", r.max_turn_rate},
                          {"max_acceleration", r.max_acceleration},
                          {"max_turn_acceleration", r.max_turn_acceleration}};
  };
  nlohmann::json policies = nlohmann::json::array();
  for (const EvaderPolicyAssignment& a : s.evader_policies)
    policies.push_back(std::to_string(a.evader) + "=" + a.policy.text());
  return {{"control_rate", s.control_rate},
          {"motion_capture",
           {{"rate", s.motion_capture.rate},
            {"position_noise", s.motion_capture.position_noise},
            {"heading_noise", s.motion_capture.heading_noise},
            {"latency", s.motion_capture.latency},
            {"dropout", s.motion_capture.dropout}}},
          {"kalman",
           {{"process_noise", s.kalman.process_noise},
            {"measurement_noise", s.kalman.measurement_noise}}},
          {"pursuer_robot", robot(s.pursuer_robot)},
          {"evader_robot", robot(s.evader_robot)},
          {"k_alpha", s.k_alpha},
          {"k_beta", s.k_beta},
          {"arrival_radius", s.arrival_radius},
          {"replan",
           {{"rate", s.replan.rate},
            {"budget", s.replan.budget},
            {"nodes", s.replan.nodes},
            {"background", s.replan.background}}},
          {"evader_policies", policies},
          {"real_time", s.real_time},
          {"seed", s.seed}};
}

nlohmann::json trials_to_json(const TrialsSummary& trials) {
  nlohmann::json outcomes = nlohmann::json::array();
  for (const Outcome& o : trials.outcomes) outcomes.push_back(outcome_to_json(o));
  return {{"count", trials.outcomes.size()},
          {"median", outcome_to_json(trials.median)},
          {"p5", outcome_to_json(trials.p5)},
          {"p95", outcome_to_json(trials.p95)},
          {"escape_rate", trials.escape_rate},
          {"mean_replans", trials.mean_replans},
          {"replans_cut_short", trials.replans_cut_short},
          {"outcomes", outcomes}};
}

nlohmann::json run_to_json(const Scenario& scenario, const ClosedLoopSettings& settings,
                           const ClosedLoopResult& result, const TrialsSummary* trials) {
  // The flown game at the top level, in the members every result has (so that each figure
  // kind and the viewer draw what was flown), with the plan's method and legs; the plan's
  // model replay under "planned", and its warnings (a knife-edge the plan rests on), with the
  // flown game's evaders the time limit stopped.
  nlohmann::json j = result_to_json(scenario, result.result, "run");
  j["warnings"] = flight_warnings(scenario, result.planned);
  for (const std::string& w : time_limit_warnings(scenario, result.result.flight))
    j["warnings"].push_back("flown: " + w);
  nlohmann::json planned = flight_to_json(result.planned);
  j["planned"] = std::move(planned);
  const std::size_t n = scenario.evader_count();
  // Side by side, per evader: what the plan promised and what the loop achieved.
  nlohmann::json comparison = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const auto capture_json = [&](const std::vector<CaptureEvent>& events) {
      for (const CaptureEvent& c : events)
        if (c.evader == static_cast<int>(i))
          return nlohmann::json{{"distance", c.distance}, {"time", c.time}};
      return nlohmann::json(nullptr);
    };
    comparison.push_back({{"evader", i},
                          {"planned", capture_json(result.planned.captures)},
                          {"achieved", capture_json(result.result.flight.captures)}});
  }
  j["comparison"] = comparison;

  // The series: true and estimated states at every control instant. "trajectory" holds the
  // true positions in the shape every result has.
  nlohmann::json t = nlohmann::json::array();
  nlohmann::json p_heading = nlohmann::json::array(), p_speed = nlohmann::json::array(),
                 p_estimate = nlohmann::json::array(), p_speed_estimate = nlohmann::json::array(),
                 turning = nlohmann::json::array();
  std::vector<nlohmann::json> e_heading(n, nlohmann::json::array()),
      e_estimate(n, nlohmann::json::array()), e_speed_estimate(n, nlohmann::json::array());
  for (const ClosedLoopSample& s : result.series) {
    t.push_back(s.time);
    p_heading.push_back(s.pursuer.heading);
    p_speed.push_back(s.pursuer_speed);
    p_estimate.push_back(point_to_json(s.pursuer_estimate));
    p_speed_estimate.push_back(s.pursuer_speed_estimate);
    turning.push_back(s.stationary_turn);
    for (std::size_t i = 0; i < n; ++i) {
      e_heading[i].push_back(s.evaders[i].heading);
      e_estimate[i].push_back(point_to_json(s.evader_estimates[i]));
      e_speed_estimate[i].push_back(s.evader_speed_estimates[i]);
    }
  }
  nlohmann::json evader_series = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    evader_series.push_back({{"heading", e_heading[i]},
                             {"estimate", e_estimate[i]},
                             {"speed_estimate", e_speed_estimate[i]}});
  }
  j["series"] = {{"t", t},
                 {"pursuer",
                  {{"heading", p_heading},
                   {"speed", p_speed},
                   {"estimate", p_estimate},
                   {"speed_estimate", p_speed_estimate},
                   {"stationary_turn", turning}}},
                 {"evaders", evader_series}};
  nlohmann::json replans = nlohmann::json::array();
  for (const ReplanRecord& r : result.replans)
    replans.push_back({{"time", r.time},
                       {"applied", r.applied},
                       {"nodes", r.nodes},
                       {"seconds", r.seconds},
                       {"cut_short", r.cut_short},
                       {"taken_over", r.taken_over},
                       {"taken_over_at", r.taken_over_at ? nlohmann::json(*r.taken_over_at)
                                                         : nlohmann::json(nullptr)},
                       {"cancelled", r.cancelled},
                       {"value", outcome_to_json(r.value)},
                       {"evaders", r.evaders},
                       {"waypoints", points_to_json(r.waypoints)},
                       {"order", r.order}});
  j["replans"] = replans;
  j["replans_skipped"] = result.replans_skipped;
  j["stationary_turns"] = result.stationary_turns;
  j["seconds"] = result.seconds;
  j["closed_loop"] = closed_loop_settings_to_json(settings);
  if (trials) j["trials"] = trials_to_json(*trials);
  return j;
}

namespace {

/// A list as long as `samples` (a run's series.t): every series entry is sampled with it.
JsonField series_list(const JsonField& holder, const std::string& key, std::size_t samples) {
  const JsonField list = holder.at(key);
  if (list.size() != samples)
    list.fail("must have as many samples as series.t (" + std::to_string(samples) + ")");
  return list;
}

}  // namespace

RunRecord read_run_record(const JsonField& root, const ResultNeeds& needs) {
  RunRecord run;
  ResultNeeds all = needs;
  if (root.has("series")) all.flight = true;  // the true positions are the trajectory
  run.document = read_result(root, all);
  if (root.has("planned")) {
    if (!run.document.scenario) root.at("scenario");  // throws: the plan's game needs its evaders
    run.planned = read_flight(root.at("planned"), run.document.scenario->evader_count());
  }
  if (!root.has("series")) return run;
  const JsonField series = root.at("series");
  const JsonField times = series.at("t");
  const std::vector<double> t = times.numbers();
  // The control instants in order, as the trajectory's own samples are: the pursuer's
  // stationary turns are spans between them (docs/closed-loop.md).
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] < t[k - 1]) times.at(k).fail("must not be earlier than the sample before");
  const std::size_t samples = t.size();
  const Trajectory& truth = run.document.result.flight.trajectory;
  if (truth.t.size() != samples)
    series.at("t").fail("must have as many samples as trajectory.t (" +
                        std::to_string(truth.t.size()) + ")");
  const std::size_t n = truth.evaders.size();
  const JsonField pursuer = series.at("pursuer");
  const std::vector<Vec2> estimate = series_list(pursuer, "estimate", samples).points();
  const std::vector<double> speed_estimate =
      series_list(pursuer, "speed_estimate", samples).numbers();
  const JsonField turns = series_list(pursuer, "stationary_turn", samples);
  const std::vector<double> heading = pursuer.has("heading")
                                          ? series_list(pursuer, "heading", samples).numbers()
                                          : std::vector<double>(samples, 0.0);
  const std::vector<double> speed = pursuer.has("speed")
                                        ? series_list(pursuer, "speed", samples).numbers()
                                        : std::vector<double>(samples, 0.0);
  const JsonField evaders = series.at("evaders");
  if (evaders.size() != n)
    evaders.fail("must hold one entry per evader (" + std::to_string(n) + ")");
  std::vector<std::vector<Vec2>> e_estimate(n);
  std::vector<std::vector<double>> e_speed(n), e_heading(n);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonField e = evaders.at(i);
    e_estimate[i] = series_list(e, "estimate", samples).points();
    e_speed[i] = series_list(e, "speed_estimate", samples).numbers();
    e_heading[i] = e.has("heading") ? series_list(e, "heading", samples).numbers()
                                    : std::vector<double>(samples, 0.0);
  }
  run.series.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    ClosedLoopSample& s = run.series[k];
    s.time = t[k];
    s.pursuer = {truth.pursuer[k], heading[k]};
    s.pursuer_speed = speed[k];
    s.pursuer_estimate = estimate[k];
    s.pursuer_speed_estimate = speed_estimate[k];
    s.stationary_turn = turns.at(k).boolean();
    for (std::size_t i = 0; i < n; ++i) {
      s.evaders.push_back({truth.evaders[i][k], e_heading[i][k]});
      s.evader_estimates.push_back(e_estimate[i][k]);
      s.evader_speed_estimates.push_back(e_speed[i][k]);
    }
  }
  return run;
}

}  // namespace sentinel
