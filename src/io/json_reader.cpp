// Reading JSON field by field (sentinel/json_reader.hpp).
#include "sentinel/json_reader.hpp"

#include <cmath>
#include <limits>

#include "sentinel/error.hpp"

namespace sentinel {
namespace {

/// A short rendering of a JSON value for messages (whole arrays can be huge).
std::string compact(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  // Sentinel's documents nest a few levels deep; writing or converting a value nested 10^5
  // deep recurses once per level and overflowed the stack (found by the Python module's
  // tests: from_json("[" * 100000 + "]" * 100000)). Deeper input is refused as it is read.
  struct TooDeep {};
  const auto limit_depth = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if (depth > kMaxJsonDepth && (event == nlohmann::json::parse_event_t::object_start ||
                                  event == nlohmann::json::parse_event_t::array_start))
      throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const TooDeep&) {
    throw InputError::plain(source, "is not a Sentinel document: nested more than " +
                                        std::to_string(kMaxJsonDepth) + " levels deep");
  } catch (const nlohmann::json::exception& e) {
    // A syntax error, or a number too large for a double (out_of_range.406, found by the
    // result_reader fuzz target; fuzz/corpus/*/regression-number-overflow.json).
    // nlohmann's text starts "[json.exception.parse_error.101] parse error at line 1, column
    // 2: ..."; the user needs the place and the reason only.
    std::string reason = e.what();
    const std::size_t at = reason.find("parse error at ");
    if (at != std::string::npos)
      reason = reason.substr(at + 15);
    else if (const std::size_t bracket = reason.find("] "); bracket != std::string::npos)
      reason = reason.substr(bracket + 2);
    throw InputError::plain(source, "is not valid JSON: " + reason);
  }
}

JsonField::JsonField(const nlohmann::json& value, std::string path, std::string purpose)
    : value_(&value), path_(std::move(path)), purpose_(std::move(purpose)) {}

JsonField JsonField::root(const nlohmann::json& value, const std::string& source,
                          std::string purpose) {
  return JsonField(value, source.empty() ? "" : source + ":", std::move(purpose));
}

std::string JsonField::child(const std::string& name) const {
  if (path_.empty()) return name;
  if (path_.back() == ':') return path_ + " " + name;
  return path_ + "." + name;
}

bool JsonField::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonField JsonField::at(const std::string& key) const {
  if (!value_->is_object()) fail("must be a JSON object");
  const auto it = value_->find(key);
  if (it == value_->end()) throw InputError(child(key), "missing", "needed by " + purpose_);
  return JsonField(*it, child(key), purpose_);
}

JsonField JsonField::at(std::size_t index) const {
  if (!value_->is_array()) fail("must be a JSON list");
  std::string name = path_;
  if (!name.empty() && name.back() == ':') name += ' ';
  name += "[" + std::to_string(index) + "]";
  if (index >= value_->size()) throw InputError(name, "missing", "needed by " + purpose_);
  return JsonField((*value_)[index], name, purpose_);
}

std::size_t JsonField::size() const {
  if (!value_->is_array()) fail("must be a JSON list");
  return value_->size();
}

double JsonField::number() const {
  if (!value_->is_number()) fail("must be a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("must be finite");
  return x;
}

std::optional<double> JsonField::number_or_null() const {
  if (value_->is_null()) return std::nullopt;
  if (!value_->is_number()) fail("must be a number or null");
  return number();
}

long long JsonField::integer(long long low, long long high) const {
  // (Read as a wide integer first: a huge one must not wrap into a valid index.)
  if (!value_->is_number_integer()) fail("must be an integer");
  if (value_->is_number_unsigned() &&
      value_->get<unsigned long long>() >
          static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
    fail("must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  const long long x = value_->get<long long>();
  if (x < low || x > high)
    fail("must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return x;
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false");
  return value_->get<bool>();
}

Vec2 JsonField::point() const {
  if (!value_->is_array() || value_->size() != 2 || !(*value_)[0].is_number() ||
      !(*value_)[1].is_number())
    fail("must be a point [x, y] of two numbers");
  const Vec2 x{(*value_)[0].get<double>(), (*value_)[1].get<double>()};
  if (!std::isfinite(x.x()) || !std::isfinite(x.y())) fail("must be a finite point");
  return x;
}

std::vector<Vec2> JsonField::points() const {
  std::vector<Vec2> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).point());
  return out;
}

std::vector<double> JsonField::numbers() const {
  std::vector<double> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).number());
  return out;
}

std::string JsonField::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

Outcome JsonField::outcome(std::size_t max_escapes) const {
  Outcome o;
  o.escapes = static_cast<int>(at("escapes").integer(0, static_cast<long long>(max_escapes)));
  if (const std::optional<double> d = at("distance").number_or_null()) o.distance = *d;
  return o;
}

void JsonField::fail(const std::string& rule) const {
  throw InputError(path_.empty()         ? "result"
                   : path_.back() == ':' ? path_.substr(0, path_.size() - 1)
                                         : path_,
                   compact(*value_), rule);
}

}  // namespace sentinel
