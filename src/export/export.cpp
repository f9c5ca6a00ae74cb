// A result's paths for an autopilot, a GIS and a ground station (docs/export.md).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "sentinel/error.hpp"
#include "sentinel/export.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

ExportFormat parse_export_format(const std::string& field, const std::string& text) {
  if (text == "csv") return ExportFormat::csv;
  if (text == "geojson") return ExportFormat::geojson;
  if (text == "qgc") return ExportFormat::qgc;
  throw InputError(field, text.empty() ? "\"\"" : text, "must be csv, geojson or qgc");
}

const char* export_format_name(ExportFormat format) {
  return format == ExportFormat::csv ? "csv" : format == ExportFormat::geojson ? "geojson" : "qgc";
}

void validate_export_options(const ExportOptions& o) {
  const std::string format = export_format_name(o.format);
  if (o.origin)
    validate(*o.origin, "export.origin");
  else if (o.format != ExportFormat::csv)
    throw InputError("export.origin", "missing",
                     "the " + format +
                         " format is geographic: give the arena's origin as "
                         "latitude, longitude[, altitude]");
  if (o.evaders && o.format != ExportFormat::csv)
    throw InputError("export.evaders", "true",
                     o.format == ExportFormat::geojson
                         ? "applies to csv only (geojson always holds the evaders' paths)"
                         : "applies to csv only (a mission flies the pursuer's path only)");
  for (const auto& [name, value] :
       {std::pair<const char*, const std::optional<double>&>{"export.altitude", o.altitude},
        {"export.tolerance", o.tolerance}}) {
    if (!value) continue;
    if (o.format != ExportFormat::qgc)
      throw InputError(name, format_number(*value), "applies to the qgc format only");
    if (!(std::isfinite(*value) && *value > 0.0 && *value <= 1e5))
      throw InputError(name, format_number(*value), "must be > 0 and at most 100000 metres");
  }
}

std::vector<TimedPose> timed_poses(const std::vector<double>& t, const std::vector<Vec2>& path,
                                   const std::vector<double>& heading) {
  const std::size_t n = std::min(t.size(), path.size());
  const bool vehicle = heading.size() == n && n > 0;
  std::vector<TimedPose> out(n);
  // A point pursuer standing still at the start faces where it first goes.
  double travel = vehicle ? heading[0] : 0.0;
  if (!vehicle)
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (const Vec2 step = path[k + 1] - path[k]; step.norm() > 0.0) {
        travel = std::atan2(step.y(), step.x());
        break;
      }
  for (std::size_t k = 0; k < n; ++k) {
    out[k].t = t[k];
    out[k].position = path[k];
    if (k + 1 == n) {
      out[k].heading = vehicle ? heading[k] : travel;
      out[k].speed = k > 0 ? out[k - 1].speed : 0.0;
      break;
    }
    const Vec2 step = path[k + 1] - path[k];
    const double chord = step.norm(), dt = t[k + 1] - t[k];
    double length = chord;
    if (vehicle) {
      out[k].heading = heading[k];
      // On an arc the chord is 2ρ·sin(Δθ/2) of a path ρ·Δθ long (docs/dubins.md).
      const double turn =
          std::abs(std::remainder(heading[k + 1] - heading[k], 2 * std::numbers::pi));
      if (turn > 1e-9) length = chord * (0.5 * turn) / std::sin(0.5 * turn);
    } else {
      if (chord > 0.0) travel = std::atan2(step.y(), step.x());
      out[k].heading = travel;  // (standing still: the last direction of travel)
    }
    out[k].speed = dt > 0.0 ? length / dt : (k > 0 ? out[k - 1].speed : 0.0);
  }
  return out;
}

namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::vector<std::size_t> simplify_path(const std::vector<Vec2>& path, double tolerance) {
  if (path.size() <= 2) {
    std::vector<std::size_t> all(path.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    return all;
  }
  std::vector<bool> keep(path.size(), false);
  keep.front() = keep.back() = true;
  // Ramer–Douglas–Peucker with an explicit stack: a path of 10^5 samples recurses no deeper.
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, path.size() - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    std::size_t at = first;
    for (std::size_t k = first + 1; k < last; ++k) {
      const double d = distance_to_segment(path[k], path[first], path[last]);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (worst > tolerance) {
      keep[at] = true;
      spans.emplace_back(first, at);
      spans.emplace_back(at, last);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < keep.size(); ++k)
    if (keep[k]) kept.push_back(k);
  return kept;
}

namespace {

/// The arena drawn on the Earth must not wrap: GeoJSON and a mission cannot hold an arena that
/// crosses the 180° meridian or a pole unsplit (RFC 7946 §3.1.9).
void require_arena_on_one_side(const ResultDocument& d, const GeoOrigin& origin) {
  const LocalFrame frame(origin);
  const double w = d.scenario->arena.width, h = d.scenario->arena.height;
  double lo = 180.0, hi = -180.0;
  for (const Vec2& corner : {Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h), Vec2(0.5 * w, h)}) {
    const double lon = frame.to_geodetic(corner).longitude;
    lo = std::min(lo, lon);
    hi = std::max(hi, lon);
  }
  if (hi - lo > 180.0)
    throw InputError("export.origin",
                     format_number(origin.latitude) + "," + format_number(origin.longitude),
                     "puts the arena across the 180° meridian or a pole, which a GeoJSON file "
                     "and a mission cannot hold unsplit: move the origin");
}

void require_trajectory(const ResultDocument& d) {
  if (!d.scenario) throw InputError("scenario", "missing", "an export needs the result's scenario");
  if (!d.has_flight || d.result.flight.trajectory.t.empty())
    throw InputError("trajectory", "missing",
                     "an export needs a result with a path (value, simulate, plan, optimize or "
                     "run --json); a map has none");
}

std::string csv_text(const ResultDocument& d, const ExportOptions& o) {
  const Trajectory& tr = d.result.flight.trajectory;
  std::optional<LocalFrame> frame;
  if (o.origin) frame.emplace(*o.origin);
  std::ostringstream out;
  if (o.evaders) out << "player,";
  out << "t,x,y,heading,speed";
  if (frame) out << ",latitude,longitude,course";
  out << "\n";
  const auto rows = [&](const std::string& player, const std::vector<Vec2>& path,
                        const std::vector<double>& heading) {
    for (const TimedPose& p : timed_poses(tr.t, path, heading)) {
      if (o.evaders) out << player << ",";
      out << format_number(p.t) << "," << format_number(p.position.x()) << ","
          << format_number(p.position.y()) << "," << format_number(p.heading) << ","
          << format_number(p.speed);
      if (frame) {
        const GeoPoint g = frame->to_geodetic(p.position);
        out << "," << format_number(g.latitude) << "," << format_number(g.longitude) << ","
            << format_number(frame->course(p.position, p.heading));
      }
      out << "\n";
    }
  };
  rows("P", tr.pursuer, tr.heading);
  if (o.evaders)
    for (std::size_t i = 0; i < tr.evaders.size(); ++i) {
      std::string player(1, 'E');  // (not "E" + ...: GCC 12 warns falsely, -Warray-bounds)
      player += std::to_string(i);
      rows(player, tr.evaders[i], {});
    }
  return out.str();
}

nlohmann::json lon_lat(const LocalFrame& frame, const Vec2& xy) {
  const GeoPoint g = frame.to_geodetic(xy);
  return nlohmann::json::array({g.longitude, g.latitude});  // RFC 7946 §3.1.1: longitude first
}

/// A path as a LineString; a path of one sample (a game over at its start) as a Point, since
/// a LineString needs two positions (RFC 7946 §3.1.4).
nlohmann::json path_geometry(const LocalFrame& frame, const std::vector<Vec2>& path) {
  if (path.size() < 2) return {{"type", "Point"}, {"coordinates", lon_lat(frame, path.front())}};
  nlohmann::json coordinates = nlohmann::json::array();
  for (const Vec2& p : path) coordinates.push_back(lon_lat(frame, p));
  return {{"type", "LineString"}, {"coordinates", coordinates}};
}

nlohmann::json feature(nlohmann::json geometry, nlohmann::json properties) {
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

std::string geojson_text(const ResultDocument& d, const ExportOptions& o) {
  const Scenario& sc = *d.scenario;
  const Flight& flight = d.result.flight;
  const Trajectory& tr = flight.trajectory;
  const LocalFrame frame(*o.origin);
  nlohmann::json features = nlohmann::json::array();
  // Polygons' outer rings counter-clockwise and closed (RFC 7946 §3.1.6).
  const double w = sc.arena.width, h = sc.arena.height;
  nlohmann::json arena = nlohmann::json::array();
  for (const Vec2& corner : {Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h), Vec2(0, 0)})
    arena.push_back(lon_lat(frame, corner));
  features.push_back(feature({{"type", "Polygon"}, {"coordinates", {arena}}},
                             {{"role", "arena"}, {"width", w}, {"height", h}}));
  nlohmann::json house = nlohmann::json::array();
  constexpr int kSides = 72;
  for (int k = 0; k <= kSides; ++k) {
    const double a = 2.0 * std::numbers::pi * (k % kSides) / kSides;
    house.push_back(lon_lat(
        frame, sc.safe_house.center + sc.safe_house.radius * Vec2(std::cos(a), std::sin(a))));
  }
  features.push_back(feature({{"type", "Polygon"}, {"coordinates", {house}}},
                             {{"role", "safe_house"},
                              {"radius", sc.safe_house.radius},
                              {"center", lon_lat(frame, sc.safe_house.center)}}));
  nlohmann::json pursuer = {{"role", "pursuer"}, {"times", tr.t}, {"speed", sc.pursuer.speed}};
  if (!tr.heading.empty()) {
    pursuer["headings"] = tr.heading;  // the arena's, rad counter-clockwise from east
    pursuer["turn_radius"] = *sc.pursuer.turn_radius;
  }
  features.push_back(feature(path_geometry(frame, tr.pursuer), pursuer));
  for (std::size_t i = 0; i < tr.evaders.size(); ++i)
    features.push_back(feature(
        path_geometry(frame, tr.evaders[i]),
        {{"role", "evader"}, {"evader", i}, {"times", tr.t}, {"speed", sc.evaders.speed_of(i)}}));
  for (const CaptureEvent& c : flight.captures)
    features.push_back(feature(
        {{"type", "Point"}, {"coordinates", lon_lat(frame, c.point)}},
        {{"role", "capture"}, {"evader", c.evader}, {"time", c.time}, {"distance", c.distance}}));
  for (const EscapeEvent& e : flight.escape_events)
    features.push_back(feature({{"type", "Point"}, {"coordinates", lon_lat(frame, e.point)}},
                               {{"role", "escape"}, {"evader", e.evader}, {"time", e.time}}));
  nlohmann::json value = {{"escapes", flight.value.escapes}};
  value["distance"] = std::isfinite(flight.value.distance) ? nlohmann::json(flight.value.distance)
                                                           : nlohmann::json(nullptr);
  nlohmann::json out = {{"type", "FeatureCollection"}, {"features", features}};
  // A foreign member (RFC 7946 §6.1): where the arena lies and what the result was.
  out["sentinel"] = {
      {"origin",
       {{"latitude", o.origin->latitude},
        {"longitude", o.origin->longitude},
        {"altitude", o.origin->altitude}}},
      {"frame", "x east, y north in the tangent plane at the origin (docs/export.md)"},
      {"kind", d.kind},
      {"value", value}};
  return out.dump(1) + "\n";
}

std::string qgc_text(const ResultDocument& d, const ExportOptions& o) {
  const Scenario& sc = *d.scenario;
  const Trajectory& tr = d.result.flight.trajectory;
  const LocalFrame frame(*o.origin);
  const double altitude = o.altitude.value_or(50.0);
  const double tolerance = o.tolerance.value_or(0.01 * std::max(sc.arena.width, sc.arena.height));
  // MAVLink's MAV_CMD numbers and frames (mavlink.io common.xml), as QGroundControl's plan
  // format writes them (docs.qgroundcontrol.com, "Plan File Format").
  constexpr int kNavWaypoint = 16, kDoChangeSpeed = 178;
  constexpr int kFrameMission = 2, kFrameGlobalRelativeAltitude = 3;
  const bool vehicle = sc.pursuer.turn_radius.has_value();
  nlohmann::json items = nlohmann::json::array();
  int jump = 0;
  // The pursuer's speed, throttle unchanged (-1): as airspeed (type 0) for a fixed wing, which
  // flies by it (the game has no wind, so the two agree), as ground speed (1) otherwise.
  items.push_back({{"autoContinue", true},
                   {"command", kDoChangeSpeed},
                   {"doJumpId", ++jump},
                   {"frame", kFrameMission},
                   {"params", {vehicle ? 0 : 1, sc.pursuer.speed, -1, 0, 0, 0, 0}},
                   {"type", "SimpleItem"}});
  for (std::size_t k : simplify_path(tr.pursuer, tolerance)) {
    const GeoPoint g = frame.to_geodetic(tr.pursuer[k]);
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", altitude},
                     {"AltitudeMode", 1},  // relative to home
                     {"autoContinue", true},
                     {"command", kNavWaypoint},
                     {"doJumpId", ++jump},
                     {"frame", kFrameGlobalRelativeAltitude},
                     // hold 0 s, acceptance radius, pass through, yaw unchanged (null: NaN)
                     {"params", {0, tolerance, 0, nullptr, g.latitude, g.longitude, altitude}},
                     {"type", "SimpleItem"}});
  }
  nlohmann::json mission = {
      {"cruiseSpeed", sc.pursuer.speed},
      {"firmwareType", 0},  // MAV_AUTOPILOT_GENERIC: QGroundControl loads it for either autopilot
      {"globalPlanAltitudeMode", 1},
      {"hoverSpeed", sc.pursuer.speed},
      {"items", items},
      {"plannedHomePosition", {o.origin->latitude, o.origin->longitude, o.origin->altitude}},
      // MAV_TYPE: a vehicle with a turn radius flies as a fixed wing (1); one that turns on the
      // spot as a quadrotor (2).
      {"vehicleType", vehicle ? 1 : 2},
      {"version", 2}};
  nlohmann::json plan = {{"fileType", "Plan"},
                         {"geoFence",
                          {{"circles", nlohmann::json::array()},
                           {"polygons", nlohmann::json::array()},
                           {"version", 2}}},
                         {"groundStation", "Sentinel"},
                         {"mission", mission},
                         {"rallyPoints", {{"points", nlohmann::json::array()}, {"version", 2}}},
                         {"version", 1}};
  return plan.dump(4) + "\n";
}

}  // namespace

std::string export_result(const ResultDocument& document, const ExportOptions& options) {
  validate_export_options(options);
  require_trajectory(document);
  if (options.origin) require_arena_on_one_side(document, *options.origin);
  switch (options.format) {
    case ExportFormat::csv:
      return csv_text(document, options);
    case ExportFormat::geojson:
      return geojson_text(document, options);
    case ExportFormat::qgc:
      return qgc_text(document, options);
  }
  return {};
}

}  // namespace sentinel
