// Plans an autopilot takes (docs/export.md): a result's pursuer path as timed poses (CSV), as
// WGS 84 features (GeoJSON, RFC 7946) or as a QGroundControl mission (.plan), the arena placed
// on the Earth by a geographic origin.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sentinel/geometry.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel {

/// Where the arena's origin lies on the Earth (WGS 84). The arena's x axis points east and its
/// y axis north, in the local tangent plane at the origin (docs/export.md "The frame").
struct GeoOrigin {
  double latitude = 0.0;   ///< degrees, [-90, 90]
  double longitude = 0.0;  ///< degrees, [-180, 180]
  double altitude = 0.0;   ///< metres above the ellipsoid, [-12000, 100000]
};
/// Throws InputError naming "`field` latitude" (longitude, altitude) for a value out of range.
void validate(const GeoOrigin& origin, const std::string& field);
/// "LAT,LON" or "LAT,LON,ALT" (decimal degrees, metres), validated; errors name `field`.
GeoOrigin parse_geo_origin(const std::string& field, const std::string& text);

/// A point on the Earth: degrees, and metres above the ellipsoid.
struct GeoPoint {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

/// The arena's local tangent plane (east, north, up at the origin) and WGS 84, by
/// GeographicLib's LocalCartesian.
class LocalFrame {
 public:
  explicit LocalFrame(const GeoOrigin& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&) = delete;
  LocalFrame& operator=(const LocalFrame&) = delete;

  /// The point of the tangent plane at (x, y), `up` metres above it.
  GeoPoint to_geodetic(const Vec2& xy, double up = 0.0) const;
  /// The course over the ground (degrees clockwise from true north at `xy`, [0, 360)) of a
  /// motion along `heading` (rad counter-clockwise from the arena's x axis) at `xy`.
  double course(const Vec2& xy, double heading) const;
  /// The arena's coordinates of `point` (its height above the plane dropped).
  Vec2 to_local(const GeoPoint& point) const;

 private:
  struct Impl;
  Impl* impl_;
};

enum class ExportFormat { csv, geojson, qgc };
/// "csv", "geojson" or "qgc"; anything else is an InputError naming `field`.
ExportFormat parse_export_format(const std::string& field, const std::string& text);
const char* export_format_name(ExportFormat format);

/// One options struct for the three formats; a field that does not apply to the chosen format
/// must be left at its default (validate_export_options names it otherwise).
struct ExportOptions {
  ExportFormat format = ExportFormat::csv;
  /// Required for geojson and qgc; for csv it adds latitude, longitude and course columns.
  std::optional<GeoOrigin> origin;
  /// csv: the evaders' paths as well (a `player` column then names each row's player).
  bool evaders = false;
  /// qgc: the mission's altitude above the home position (m, > 0).
  std::optional<double> altitude;
  /// qgc: how far the mission's straight legs may stray from the planned path (m, > 0); also
  /// the waypoints' acceptance radius. Default: 1 % of the arena's larger side.
  std::optional<double> tolerance;
};
/// Throws InputError naming the field ("origin", "evaders", "altitude", "tolerance") that is
/// missing for the format, set where the format has no use for it, or out of range.
void validate_export_options(const ExportOptions& options);

/// The text of the export (docs/export.md): `document` must hold a scenario and a flight
/// (ResultNeeds{.scenario = true, .flight = true}); its trajectory is what is exported.
std::string export_result(const ResultDocument& document, const ExportOptions& options);

/// The pursuer's timed poses of a trajectory (the rows of the CSV): the heading is a vehicle's
/// recorded one, or a point pursuer's direction of travel to the next sample (the last one
/// kept); the speed is the path length to the next sample over its time (arcs measured as
/// arcs), the last sample's the one before it.
struct TimedPose {
  double t = 0.0;
  Vec2 position{0.0, 0.0};
  double heading = 0.0;
  double speed = 0.0;
};
std::vector<TimedPose> timed_poses(const std::vector<double>& t, const std::vector<Vec2>& path,
                                   const std::vector<double>& heading);

/// Ramer–Douglas–Peucker: the indices of `path` kept so that every point lies within
/// `tolerance` of the polyline through the kept ones (first and last always kept).
std::vector<std::size_t> simplify_path(const std::vector<Vec2>& path, double tolerance);

}  // namespace sentinel
