#pragma once
// Test support: error messages matched by POSIX extended regex (std::regex trips GCC 12's
// -Wmaybe-uninitialized under the sanitizers).
#include <gtest/gtest.h>
#include <regex.h>

#include <string>

#include "planner/common/error.h"

namespace manitour::testing {

/// True if `pattern` (POSIX extended) matches somewhere in `text`; a bad pattern is a test failure.
inline bool Matches(const std::string& text, const std::string& pattern) {
  regex_t re;
  if (regcomp(&re, pattern.c_str(), REG_EXTENDED | REG_NOSUB) != 0) {
    ADD_FAILURE() << "bad regex " << pattern;
    return false;
  }
  const bool found = regexec(&re, text.c_str(), 0, nullptr, 0) == 0;
  regfree(&re);
  return found;
}

/// Expects `f()` to throw an InputError whose message matches `pattern`.
template <typename F>
void ExpectInputError(F&& f, const std::string& pattern) {
  try {
    f();
    FAIL() << "expected InputError matching " << pattern;
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), pattern)) << e.what() << " !~ " << pattern;
  }
}

}  // namespace manitour::testing
