#include "dqsd/io/input_error.hpp"

namespace dqsd::io {
namespace {

std::string compose(const std::string& file, const InputError::Problem& p) {
  std::string where = file;
  if (p.line > 0) where += ":" + std::to_string(p.line);
  std::string msg = where.empty() ? "" : where + ": ";
  if (!p.field.empty()) msg += "'" + p.field + "'";
  if (!p.value.empty()) msg += " = '" + p.value + "'";
  if (!p.field.empty() || !p.value.empty()) msg += ": ";
  return msg + p.problem;
}

std::string compose(const std::string& file, const std::vector<InputError::Problem>& problems) {
  if (problems.empty()) return compose(file, InputError::Problem{0, "", "", "bad input"});
  std::string msg;
  for (const InputError::Problem& p : problems) msg += (msg.empty() ? "" : "\n") + compose(file, p);
  return msg;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string value,
                       const std::string& problem)
    : InputError(std::move(file), {Problem{line, std::move(field), std::move(value), problem}}) {}

InputError::InputError(std::string file, std::vector<Problem> problems)
    : std::runtime_error(compose(file, problems)),
      file_(std::move(file)),
      problems_(problems.empty() ? std::vector<Problem>{Problem{0, "", "", "bad input"}}
                                 : std::move(problems)) {}

}  // namespace dqsd::io
