#pragma once
// The exception for bad input: it names the file, and for each problem the line, the field and
// the value.
#include <stdexcept>
#include <string>
#include <vector>

namespace dqsd::io {

class InputError : public std::runtime_error {
 public:
  /// One problem of the file; line is 1-based, 0 when unknown.
  struct Problem {
    int line = 0;
    std::string field, value, problem;
  };

  /// line is 1-based; 0 when unknown.
  InputError(std::string file, int line, std::string field, std::string value,
             const std::string& problem);
  /// Every problem found in the file (at least one), a line of the message each, in this order.
  InputError(std::string file, std::vector<Problem> problems);

  const std::string& file() const { return file_; }
  /// The first problem's.
  int line() const { return problems_.front().line; }
  const std::string& field() const { return problems_.front().field; }
  const std::string& value() const { return problems_.front().value; }
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::string file_;
  std::vector<Problem> problems_;
};

}  // namespace dqsd::io
