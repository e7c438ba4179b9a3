#ifndef FLEXBEAM_TESTS_FUZZ_SUPPORT_H_
#define FLEXBEAM_TESTS_FUZZ_SUPPORT_H_

// The verdict of the fuzz-style tests: a call either throws a documented exception with a
// message, or returns a finite result.

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace test {

/** Runs `call`, which returns whether its result was finite. Documented exceptions are
std::invalid_argument (bad input) and std::runtime_error (a state the model cannot represent),
plus those `alsoDocumented` accepts (e.g. Simbody's stage errors); any other exception, or a
message too short to say anything, fails. */
inline void expectDocumentedOutcome(
    const std::string& what, const std::function<bool()>& call,
    const std::function<bool(const std::exception&)>& alsoDocumented = nullptr) {
    try {
        EXPECT_TRUE(call()) << what << ": returned a non-finite result";
    } catch (const std::exception& e) {
        const bool documented = dynamic_cast<const std::invalid_argument*>(&e) ||
                                dynamic_cast<const std::runtime_error*>(&e) ||
                                (alsoDocumented && alsoDocumented(e));
        EXPECT_TRUE(documented) << what << ": undocumented exception type: " << e.what();
        EXPECT_GT(std::string(e.what()).size(), 10u) << what << ": " << e.what();
    }
}

}  // namespace test
}  // namespace flexbeam

#endif  // FLEXBEAM_TESTS_FUZZ_SUPPORT_H_
