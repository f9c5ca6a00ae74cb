// The arena on the Earth: a local tangent plane at a WGS 84 origin (docs/export.md "The frame").
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "sentinel/error.hpp"
#include "sentinel/export.hpp"
#include "sentinel/format.hpp"
#include "sentinel/number_text.hpp"

namespace sentinel {

void validate(const GeoOrigin& origin, const std::string& field) {
  const auto check = [&](const char* name, double value, double lo, double hi, const char* unit) {
    if (!(std::isfinite(value) && value >= lo && value <= hi))
      throw InputError(
          field + " " + name, format_number(value),
          "must be from " + format_number(lo) + " to " + format_number(hi) + " " + unit);
  };
  check("latitude", origin.latitude, -90.0, 90.0, "degrees");
  // At a pole the tangent plane has no north for the arena's y axis.
  if (std::abs(origin.latitude) == 90.0)
    throw InputError(field + " latitude", format_number(origin.latitude),
                     "must lie strictly between -90 and 90 degrees: at a pole no direction is "
                     "north");
  check("longitude", origin.longitude, -180.0, 180.0, "degrees");
  // (From below the deepest ocean floor to the edge of space: anything else is a typo.)
  check("altitude", origin.altitude, -12000.0, 100000.0, "metres above the WGS 84 ellipsoid");
}

GeoOrigin parse_geo_origin(const std::string& field, const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    // (" 45, 10" as typed: the spaces around a number say nothing)
    const std::size_t first = part.find_first_not_of(" \t"), last = part.find_last_not_of(" \t");
    parts.push_back(first == std::string::npos ? "" : part.substr(first, last - first + 1));
  }
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError(field, text.empty() ? "\"\"" : text,
                     "must be LAT,LON or LAT,LON,ALT (decimal degrees, metres), e.g. "
                     "47.3977,8.5456,488");
  const RealRule any{.unbounded = true};
  GeoOrigin origin;
  origin.latitude = parse_real(field + " latitude", parts[0], any);
  origin.longitude = parse_real(field + " longitude", parts[1], any);
  if (parts.size() == 3) origin.altitude = parse_real(field + " altitude", parts[2], any);
  validate(origin, field);
  return origin;
}

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian plane;
};

LocalFrame::LocalFrame(const GeoOrigin& origin)
    : impl_(new Impl{
          GeographicLib::LocalCartesian(origin.latitude, origin.longitude, origin.altitude)}) {}

LocalFrame::~LocalFrame() {
  delete impl_;
}

GeoPoint LocalFrame::to_geodetic(const Vec2& xy, double up) const {
  GeoPoint p;
  impl_->plane.Reverse(xy.x(), xy.y(), up, p.latitude, p.longitude, p.altitude);
  return p;
}

double LocalFrame::course(const Vec2& xy, double heading) const {
  // The direction in the origin's east-north-up axes, turned into the axes of the point itself:
  // LocalCartesian's rotation M takes the point's ENU to the origin's, so its transpose the other
  // way (row-major). Far from the origin true north is not the arena's y axis.
  double lat = 0.0, lon = 0.0, h = 0.0;
  std::vector<double> m(9);
  impl_->plane.Reverse(xy.x(), xy.y(), 0.0, lat, lon, h, m);
  const double ex = std::cos(heading), ey = std::sin(heading);
  const double east = m[0] * ex + m[3] * ey, north = m[1] * ex + m[4] * ey;
  double degrees = std::atan2(east, north) * 180.0 / std::numbers::pi;
  if (degrees < 0.0) degrees += 360.0;
  return degrees >= 360.0 ? 0.0 : degrees;
}

Vec2 LocalFrame::to_local(const GeoPoint& point) const {
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->plane.Forward(point.latitude, point.longitude, point.altitude, x, y, z);
  return {x, y};
}

}  // namespace sentinel
