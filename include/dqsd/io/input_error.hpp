#pragma once
// The exception for bad input: it names the file, the field and the value.
#include <stdexcept>
#include <string>

namespace dqsd::io {

class InputError : public std::runtime_error {
 public:
  /// line is 1-based; 0 when unknown.
  InputError(std::string file, int line, std::string field, std::string value,
             const std::string& problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }

 private:
  std::string file_, field_, value_;
  int line_;
};

}  // namespace dqsd::io
