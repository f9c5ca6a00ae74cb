// Reading a JSON document field by field, every value checked on the way, so that whoever uses
// what was read never meets a surprise: a missing or malformed member is an InputError that
// names it ("snapshots[2].tree.nodes[7].position", "--waypoints plan.json: legs[0].chase"), its
// value and the rule, before anything is computed or written. Every reader of Sentinel's
// documents (the results, maps, sweeps) is built on it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/game_state.hpp"
#include "sentinel/geometry.hpp"

namespace sentinel {

/// How deep a JSON document Sentinel reads may nest (its own nest about six levels).
inline constexpr int kMaxJsonDepth = 256;
/// Parses JSON; InputError naming `source` with the line, column and reason when it is not,
/// or when it nests deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// A JSON value together with its place in the document, for messages.
class JsonField {
 public:
  /// The document's root. `source` names the document in messages ("" when the path alone is
  /// enough); `purpose` says what needs the values ("the tree figure"); it ends every
  /// "missing" message.
  static JsonField root(const nlohmann::json& value, const std::string& source,
                        std::string purpose);

  const nlohmann::json& json() const { return *value_; }
  /// The member's place: "legs[0].chase", or "SOURCE: legs[0].chase".
  const std::string& path() const { return path_; }

  bool has(const std::string& key) const;
  /// The member `key`; InputError when this is not an object or the member is missing.
  JsonField at(const std::string& key) const;
  /// The element `index`; InputError when this is not an array or is too short.
  JsonField at(std::size_t index) const;
  /// Element count of an array; InputError when this is not one.
  std::size_t size() const;
  bool is_null() const { return value_->is_null(); }
  /// A finite number.
  double number() const;
  /// A finite number or null (nullopt).
  std::optional<double> number_or_null() const;
  /// An integer in [low, high].
  long long integer(long long low, long long high) const;
  /// true or false.
  bool boolean() const;
  /// [x, y] of two finite numbers.
  Vec2 point() const;
  /// A list of points.
  std::vector<Vec2> points() const;
  /// A list of finite numbers.
  std::vector<double> numbers() const;
  std::string string() const;
  /// {"escapes": n, "distance": J or null}: an Outcome (distance +∞ when null).
  Outcome outcome(std::size_t max_escapes) const;
  /// Throws InputError(path, compact value, rule).
  [[noreturn]] void fail(const std::string& rule) const;

 private:
  JsonField(const nlohmann::json& value, std::string path, std::string purpose);
  std::string child(const std::string& name) const;

  const nlohmann::json* value_;
  std::string path_;
  std::string purpose_;
};

}  // namespace sentinel
