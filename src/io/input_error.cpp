#include "dqsd/io/input_error.hpp"

namespace dqsd::io {
namespace {

std::string compose(const std::string& file, int line, const std::string& field,
                    const std::string& value, const std::string& problem) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  std::string msg = where.empty() ? "" : where + ": ";
  if (!field.empty()) msg += "'" + field + "'";
  if (!value.empty()) msg += " = '" + value + "'";
  if (!field.empty() || !value.empty()) msg += ": ";
  return msg + problem;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string value,
                       const std::string& problem)
    : std::runtime_error(compose(file, line, field, value, problem)),
      file_(std::move(file)),
      field_(std::move(field)),
      value_(std::move(value)),
      line_(line) {}

}  // namespace dqsd::io
