#pragma once
// EXPECT_ERROR(statement, Exception, "part", ...): the statement throws Exception (or a type
// derived from it) whose message contains every part, so that a test of bad input checks what the
// user is told (the field, the value, the rule), not only that something was thrown.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace dqsd::testing {

template <class E, class F>
void expect_error(F&& f, const char* statement, std::initializer_list<const char*> parts,
                  const char* file, int line) {
  try {
    f();
  } catch (const E& e) {
    const std::string what = e.what();
    for (const char* part : parts) {
      if (what.find(part) == std::string::npos) {
        ADD_FAILURE_AT(file, line)
            << statement << ": the message does not name '" << part << "': " << what;
      }
    }
    return;
  }
  ADD_FAILURE_AT(file, line) << statement << " did not throw";
}

}  // namespace dqsd::testing

#define EXPECT_ERROR(statement, Exception, ...)                                                   \
  ::dqsd::testing::expect_error<Exception>([&] { (void)(statement); }, #statement, {__VA_ARGS__}, \
                                           __FILE__, __LINE__)
