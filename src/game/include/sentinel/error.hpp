// The one exception type that crosses Sentinel's API boundary for bad user input.
#pragma once

#include <stdexcept>
#include <string>

namespace sentinel {

/// Thrown for invalid user input (a scenario, a setting, a file). The message names the
/// field, the offending value and what is allowed; the CLI prints it and exits with status 2.
/// Broken internal invariants are assertions, and expected outcomes (an escape, a spent
/// budget) are values, never this exception.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string value, std::string rule)
      : std::runtime_error(field + " = " + value + ": " + rule),
        field_(std::move(field)),
        value_(std::move(value)),
        rule_(std::move(rule)) {}

  /// Builds an error whose message is free-form (for files that cannot be read or parsed).
  static InputError plain(std::string field, std::string message) {
    return InputError(std::move(field), std::move(message));
  }

  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  InputError(std::string field, std::string message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)), rule_(message) {}

  std::string field_, value_, rule_;
};

}  // namespace sentinel
