// Evader policies, for the closed loop and the simulator (docs/closed-loop.md "Evaders that
// deviate").
#include "sentinel/evader_policy.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/format.hpp"
#include "sentinel/random.hpp"

namespace sentinel {

MeasuredIntent measured_intent(const OneOnOne& game, const Vec2& p, const Vec2& e) {
  const Vec2 away = e - p;
  if (away.norm() > game.capture_radius + game.epsilon) {
    const EvaderIntent intent = evader_intent(game, p, e);
    return {intent.target, intent.target, intent.escaping};
  }
  const Vec2 direction = away.norm() > 0.0 ? Vec2(away.normalized()) : Vec2(-1.0, 0.0);
  return {e + game.arena.scale() * direction, e, false};
}

Vec2 nearest_safe_point(const OneOnOne& game, const Vec2& x) {
  const Vec2 out = x - game.safe_center;
  if (out.norm() == 0.0) return game.safe_center;
  return game.safe_center + game.safe_radius * out.normalized();
}

namespace {

class IsaacsPolicy final : public EvaderPolicy {
 public:
  Vec2 goal(const OneOnOne& game, double, const Vec2& p, const Vec2& e) override {
    return measured_intent(game, p, e).evader_goal;
  }
};

class StraightPolicy final : public EvaderPolicy {
 public:
  Vec2 goal(const OneOnOne& game, double, const Vec2&, const Vec2& e) override {
    return nearest_safe_point(game, e);
  }
};

/// Isaacs' heading turned by an angle θ ~ N(0, σ²), one θ per `hold` seconds: white noise at
/// the control rate would be filtered away by the robot's own dynamics, a held turn is a real
/// deviation from the model the pursuer plans against.
class NoisyIsaacsPolicy final : public EvaderPolicy {
 public:
  NoisyIsaacsPolicy(double sigma, double hold, std::uint64_t seed)
      : sigma_(sigma), hold_(hold), rng_(seed) {}
  Vec2 goal(const OneOnOne& game, double time, const Vec2& p, const Vec2& e) override {
    while (time >= next_draw_) {
      angle_ = sigma_ * standard_normal(rng_);
      next_draw_ += hold_;
    }
    const Vec2 to = measured_intent(game, p, e).evader_goal - e;
    const double c = std::cos(angle_), s = std::sin(angle_);
    return e + Vec2(c * to.x() - s * to.y(), s * to.x() + c * to.y());
  }

 private:
  double sigma_, hold_;
  std::mt19937_64 rng_;
  double angle_ = 0.0;
  double next_draw_ = 0.0;
};

class ScriptedPolicy final : public EvaderPolicy {
 public:
  ScriptedPolicy(std::vector<Vec2> path, double arrival)
      : path_(std::move(path)), arrival_(arrival) {}
  Vec2 goal(const OneOnOne& game, double, const Vec2&, const Vec2& e) override {
    while (next_ < path_.size() && (path_[next_] - e).norm() <= arrival_) ++next_;
    return next_ < path_.size() ? path_[next_] : nearest_safe_point(game, e);
  }

 private:
  std::vector<Vec2> path_;
  double arrival_;
  std::size_t next_ = 0;
};

const char* const kSyntax =
    "must be I=KIND with I an evader index and KIND one of isaacs, straight, noisy[:SIGMA[:HOLD]] "
    "(radians, seconds), scripted:X,Y;X,Y;... (metres)";

/// A whole finite number, or nothing.
std::optional<double> number(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? at : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

std::string evader_policy_kind_name(EvaderPolicySpec::Kind kind) {
  switch (kind) {
    case EvaderPolicySpec::Kind::isaacs:
      return "isaacs";
    case EvaderPolicySpec::Kind::straight:
      return "straight";
    case EvaderPolicySpec::Kind::noisy:
      return "noisy";
    case EvaderPolicySpec::Kind::scripted:
      return "scripted";
  }
  return "isaacs";
}

void EvaderPolicySpec::validate(const Scenario& scenario, const std::string& field) const {
  if (kind == Kind::noisy) {
    if (!(heading_noise >= 0.0 && heading_noise <= std::numbers::pi))
      throw InputError(field, text(), "the heading noise σ must be >= 0 and <= π radians");
    // (At least a millisecond: one draw per hold, so a vanishing hold would draw forever.)
    if (!(hold >= 1e-3 && std::isfinite(hold)))
      throw InputError(field, text(), "the hold time must be a number of seconds >= 0.001");
  }
  if (kind == Kind::scripted) {
    if (path.empty())
      throw InputError(field, text(), "a scripted path needs at least one waypoint X,Y");
    for (const Vec2& w : path)
      if (!scenario.arena.contains(w))
        throw InputError(field, text(),
                         "waypoint " + format_point(w) + " is outside the arena [0, " +
                             format_number(scenario.arena.width) + "] x [0, " +
                             format_number(scenario.arena.height) + "]");
  }
}

void validate_evader_policies(const Scenario& scenario,
                              const std::vector<EvaderPolicyAssignment>& assignments) {
  // (The chase locates the end of a turn on the model's evaders only: docs/model.md §7.)
  if (!assignments.empty()) require_point_pursuer(scenario, "an evader policy");
  std::vector<bool> assigned(scenario.evader_count(), false);
  for (const EvaderPolicyAssignment& a : assignments) {
    const std::string value = std::to_string(a.evader) + "=" + a.policy.text();
    if (a.evader < 0 || static_cast<std::size_t>(a.evader) >= scenario.evader_count())
      throw InputError(a.field, value,
                       "the evader index must be 0 to " +
                           std::to_string(scenario.evader_count() - 1) + " (the scenario's)");
    if (assigned[a.evader])
      throw InputError(a.field, value,
                       "evader " + std::to_string(a.evader) + " is given a policy twice");
    assigned[a.evader] = true;
    a.policy.validate(scenario, a.field);
  }
}

std::unique_ptr<EvaderPolicy> EvaderPolicySpec::make(std::uint64_t seed, double arrival) const {
  switch (kind) {
    case Kind::isaacs:
      return std::make_unique<IsaacsPolicy>();
    case Kind::straight:
      return std::make_unique<StraightPolicy>();
    case Kind::noisy:
      return std::make_unique<NoisyIsaacsPolicy>(heading_noise, hold, seed);
    case Kind::scripted:
      return std::make_unique<ScriptedPolicy>(path, arrival);
  }
  return std::make_unique<IsaacsPolicy>();
}

std::string EvaderPolicySpec::text() const {
  std::string out = evader_policy_kind_name(kind);
  if (kind == Kind::noisy) {
    out += ':';
    out += format_number(heading_noise);
    out += ':';
    out += format_number(hold);
  }
  if (kind == Kind::scripted) {
    out += ':';
    for (std::size_t j = 0; j < path.size(); ++j) {
      if (j) out += ';';
      out += format_number(path[j].x());
      out += ',';
      out += format_number(path[j].y());
    }
  }
  return out;
}

std::pair<int, EvaderPolicySpec> parse_evader_policy(const std::string& text,
                                                     const std::string& field) {
  const auto fail = [&]() -> std::pair<int, EvaderPolicySpec> {
    throw InputError(field, text, kSyntax);
  };
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) return fail();
  const std::string_view index_text = std::string_view(text).substr(0, equals);
  int index = -1;
  const auto [end, error] =
      std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
  if (error != std::errc() || end != index_text.data() + index_text.size() || index < 0)
    return fail();
  const std::vector<std::string_view> parts = split(std::string_view(text).substr(equals + 1), ':');
  EvaderPolicySpec spec;
  const std::string_view kind = parts[0];
  if (kind == "isaacs" && parts.size() == 1) {
    spec.kind = EvaderPolicySpec::Kind::isaacs;
  } else if (kind == "straight" && parts.size() == 1) {
    spec.kind = EvaderPolicySpec::Kind::straight;
  } else if (kind == "noisy" && parts.size() <= 3) {
    spec.kind = EvaderPolicySpec::Kind::noisy;
    if (parts.size() >= 2) {
      const auto sigma = number(parts[1]);
      if (!sigma) return fail();
      spec.heading_noise = *sigma;
    }
    if (parts.size() == 3) {
      const auto hold = number(parts[2]);
      if (!hold) return fail();
      spec.hold = *hold;
    }
  } else if (kind == "scripted" && parts.size() == 2) {
    spec.kind = EvaderPolicySpec::Kind::scripted;
    for (std::string_view point : split(parts[1], ';')) {
      const std::vector<std::string_view> xy = split(point, ',');
      if (xy.size() != 2) return fail();
      const auto x = number(xy[0]), y = number(xy[1]);
      if (!x || !y) return fail();
      spec.path.emplace_back(*x, *y);
    }
  } else {
    return fail();
  }
  return {index, spec};
}

}  // namespace sentinel
