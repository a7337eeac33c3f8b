// A deliberately failing image: proves that failed checks are reported with file:line and turn into a non-zero
// exit status equal to the number of failed checks. CMake checks the status is exactly kExpectedFailures and that
// the report names this file and the line of each failure; the passing checks must not count.
#include <cstdint>

#include "tests/target/harness/target_test.hpp"

namespace {
volatile int four = 4;
}

VTEST(ExpectFailures, EachKindOfCheckFails) {
  VCHECK(four == 5);                   // 1: line 13
  VCHECK_EQ(four + 1, 6);              // 2: line 14
  VCHECK_NEAR(four * 0.5, 2.5, 0.1);   // 3: line 15
  VCHECK_STREQ("abc", "abd");          // 4: line 16
  VCHECK_EQ(four, 4);                  // passes
}

VTEST(ExpectFailures, RequireStopsTheCase) {
  VREQUIRE(four < 0);  // 5: line 21
  VCHECK(false);       // not reached
}

VTEST(ExpectFailures, PassingCaseStillRuns) {
  VCHECK_LT(std::int32_t{-1}, std::uint32_t{1});
}
