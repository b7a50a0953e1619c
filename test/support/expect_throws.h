#pragma once
// DSIM_EXPECT_THROWS_MESSAGE(statement, ExceptionType, regex) and DSIM_ASSERT_THROWS_MESSAGE:
// the statement must throw ExceptionType (or a type derived from it) whose what() matches
// `regex` (ECMAScript, std::regex_search: the pattern may match any part of the message), as
// Drake's DRAKE_EXPECT_THROWS_MESSAGE. Pin the part of the message that tells the user how to
// fix the problem ("must be in (0, 1]"), not the whole text. A statement that throws nothing,
// throws another type or throws a message that does not match fails the test, saying which;
// an invalid regex fails it too. The EXPECT form goes on after a failure, the ASSERT form
// returns from the test function. Header-only: needs only GoogleTest and the standard library.
#include <gtest/gtest.h>

#include <exception>
#include <regex>
#include <string>
#include <typeinfo>

namespace dsim::test::internal {

// Whether `message` matches `pattern`; the failure says what was thrown and what was expected.
inline ::testing::AssertionResult ThrownMessageMatches(const char* statement, const char* type,
                                                       const std::string& message,
                                                       const std::string& pattern) {
  try {
    if (std::regex_search(message, std::regex(pattern, std::regex::ECMAScript))) {
      return ::testing::AssertionSuccess();
    }
  } catch (const std::regex_error& e) {
    return ::testing::AssertionFailure()
           << "the expected message /" << pattern << "/ is not a valid regex: " << e.what();
  }
  return ::testing::AssertionFailure()
         << "Expected: " << statement << " throws " << type << " with a message matching /"
         << pattern << "/\n  Actual: it throws " << type << " with message \"" << message << "\"";
}

// What the exception in flight is, for a failure: call only inside a catch block.
inline std::string DescribeCurrentException() {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string("an exception of another type (") + typeid(e).name() + ") with message \"" +
           e.what() + "\"";
  } catch (...) {
    return "something that is not a std::exception";
  }
}

}  // namespace dsim::test::internal

// The result of running `statement`, as a ::testing::AssertionResult.
#define DSIM_THROWS_MESSAGE_RESULT_(statement, exception_type, pattern)                        \
  [&]() -> ::testing::AssertionResult {                                                        \
    try {                                                                                      \
      statement;                                                                               \
    } catch (const exception_type& dsim_thrown_) {                                             \
      return ::dsim::test::internal::ThrownMessageMatches(#statement, #exception_type,         \
                                                          dsim_thrown_.what(), pattern);       \
    } catch (...) {                                                                            \
      return ::testing::AssertionFailure()                                                     \
             << "Expected: " #statement " throws " #exception_type << "\n  Actual: it throws " \
             << ::dsim::test::internal::DescribeCurrentException();                            \
    }                                                                                          \
    return ::testing::AssertionFailure() << "Expected: " #statement " throws " #exception_type \
                                         << "\n  Actual: it throws nothing";                   \
  }()

// `on_failure` is GoogleTest's own GTEST_NONFATAL_FAILURE_ or GTEST_FATAL_FAILURE_ (what
// EXPECT_TRUE and ASSERT_TRUE use); the switch keeps a following `else` unambiguous, as in
// GoogleTest.
#define DSIM_THROWS_MESSAGE_IMPL_(statement, exception_type, pattern, on_failure) \
  switch (0)                                                                      \
  case 0:                                                                         \
  default:                                                                        \
    if (const ::testing::AssertionResult dsim_throws_result_ =                    \
            DSIM_THROWS_MESSAGE_RESULT_(statement, exception_type, pattern)) {    \
    } else                                                                        \
      on_failure(dsim_throws_result_.message())

#define DSIM_EXPECT_THROWS_MESSAGE(statement, exception_type, pattern) \
  DSIM_THROWS_MESSAGE_IMPL_(statement, exception_type, pattern, GTEST_NONFATAL_FAILURE_)

#define DSIM_ASSERT_THROWS_MESSAGE(statement, exception_type, pattern) \
  DSIM_THROWS_MESSAGE_IMPL_(statement, exception_type, pattern, GTEST_FATAL_FAILURE_)
