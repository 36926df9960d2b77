#pragma once
// Strict reading of YAML mappings for the io readers (internal to src/io).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dqsd/io/input_error.hpp"

namespace dqsd::io {

/// The value problems of one document (a number out of its range, an unknown key), collected so
/// that the reader reports them all at once. Problems of structure (bad YAML, a missing field, a
/// list where a number belongs) stop the reading where they are.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(InputError::Problem p) { list_.push_back(std::move(p)); }
  /// Throws an InputError listing every problem so far, in the order of their lines (those of
  /// unknown line last), if there are any.
  void throw_if_any() const {
    if (list_.empty()) return;
    std::vector<InputError::Problem> sorted = list_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
      return (a.line == 0 ? 1 << 30 : a.line) < (b.line == 0 ? 1 << 30 : b.line);
    });
    throw InputError(file_, std::move(sorted));
  }

 private:
  std::string file_;
  std::vector<InputError::Problem> list_;
};

/// Strict access to one YAML mapping: every key read is recorded, the rest are errors. With a
/// Problems list, a value's problem is added to it and reading goes on with a stand-in value (the
/// nearest in range; 1, or the range's low end, for a non-finite number); without, it throws at
/// once.
class Mapping {
 public:
  Mapping(const YAML::Node& node, std::string file, std::string prefix,
          Problems* problems = nullptr)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)), problems_(problems) {
    if (!node_.IsMap()) {
      throw InputError(file_, line(node_), prefix_.empty() ? "(top level)" : prefix_, "",
                       "expected a mapping of keys to values");
    }
  }

  static int line(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

  std::string path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }

  bool has(const std::string& key) {
    seen_.insert(key);
    return static_cast<bool>(node_[key]);
  }

  YAML::Node get(const std::string& key) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) throw InputError(file_, line(node_), path(key), "", "required field is missing");
    return n;
  }

  /// The number at key; a non-finite one is reported and gives none.
  std::optional<double> finite_number(const std::string& key) {
    const YAML::Node n = get(key);
    double value = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, value)) {
      throw InputError(file_, line(n), path(key), n.IsScalar() ? n.Scalar() : "(not a scalar)",
                       "expected a number");
    }
    if (std::isfinite(value)) return value;
    report(key, "must be finite");
    return std::nullopt;
  }

  double number(const std::string& key) { return finite_number(key).value_or(1.0); }

  double positive(const std::string& key) {
    const std::optional<double> value = finite_number(key);
    if (value && *value <= 0.0) report(key, "must be > 0");
    return value && *value > 0.0 ? *value : 1.0;
  }

  std::string text(const std::string& key) {
    const YAML::Node n = get(key);
    if (!n.IsScalar()) throw InputError(file_, line(n), path(key), "", "expected a string");
    return n.Scalar();
  }

  Mapping child(const std::string& key) { return Mapping(get(key), file_, path(key), problems_); }

  /// A mapping inside this one's document that is not one of its keys (a list's element).
  Mapping nested(const YAML::Node& node, std::string prefix) const {
    return Mapping(node, file_, std::move(prefix), problems_);
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const YAML::Node n = node_[key];
    throw InputError(file_, n ? line(n) : line(node_), path(key),
                     n && n.IsScalar() ? n.Scalar() : "", problem);
  }

  /// A value's problem: added to the Problems list, or thrown without one.
  void report(const std::string& key, const std::string& problem) const {
    if (problems_ == nullptr) fail(key, problem);
    const YAML::Node n = node_[key];
    problems_->add(
        {n ? line(n) : line(node_), path(key), n && n.IsScalar() ? n.Scalar() : "", problem});
  }

  double in_range(const std::string& key, double lo, double hi) {
    const std::optional<double> value = finite_number(key);
    if (!value) return lo;
    if (*value < lo || *value > hi) {
      report(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return std::clamp(*value, lo, hi);
    }
    return *value;
  }

  bool boolean(const std::string& key) {
    const YAML::Node n = get(key);
    bool value = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value))
      fail(key, "expected true or false");
    return value;
  }

  YAML::Node sequence(const std::string& key) {
    const YAML::Node n = get(key);
    if (!n.IsSequence()) fail(key, "expected a list");
    return n;
  }

  /// Every key that was not read is an error.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (seen_.count(key)) continue;
      if (problems_ == nullptr)
        throw InputError(file_, line(kv.first), path(key), "", "unknown key");
      problems_->add({line(kv.first), path(key), "", "unknown key"});
    }
  }

  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
  Problems* problems_;  ///< not owned; none: throw at the first problem
};

}  // namespace dqsd::io
