#pragma once
// Strict reading of YAML mappings for the io readers (internal to src/io).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>

#include "dqsd/io/input_error.hpp"

namespace dqsd::io {

/// Strict access to one YAML mapping: every key read is recorded, the rest are errors.
class Mapping {
 public:
  Mapping(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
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

  double number(const std::string& key) {
    const YAML::Node n = get(key);
    double value = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, value)) {
      throw InputError(file_, line(n), path(key), n.IsScalar() ? n.Scalar() : "(not a scalar)",
                       "expected a number");
    }
    if (!std::isfinite(value)) {
      throw InputError(file_, line(n), path(key), n.Scalar(), "must be finite");
    }
    return value;
  }

  double positive(const std::string& key) {
    const double value = number(key);
    if (value <= 0.0) {
      throw InputError(file_, line(node_[key]), path(key), node_[key].Scalar(), "must be > 0");
    }
    return value;
  }

  std::string text(const std::string& key) {
    const YAML::Node n = get(key);
    if (!n.IsScalar()) throw InputError(file_, line(n), path(key), "", "expected a string");
    return n.Scalar();
  }

  Mapping child(const std::string& key) { return Mapping(get(key), file_, path(key)); }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const YAML::Node n = node_[key];
    throw InputError(file_, n ? line(n) : line(node_), path(key),
                     n && n.IsScalar() ? n.Scalar() : "", problem);
  }

  double in_range(const std::string& key, double lo, double hi) {
    const double value = number(key);
    if (value < lo || value > hi) {
      fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return value;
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
      if (!seen_.count(key)) {
        throw InputError(file_, line(kv.first), path(key), "", "unknown key");
      }
    }
  }

  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

}  // namespace dqsd::io
