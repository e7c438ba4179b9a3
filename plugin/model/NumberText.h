#ifndef FLEXBEAM_MODEL_NUMBER_TEXT_H_
#define FLEXBEAM_MODEL_NUMBER_TEXT_H_

#include <cstdio>
#include <cstdlib>
#include <string>

namespace flexbeam {

/** `x` in the fewest significant digits that read back as exactly `x`, for error messages: a
value just past a limit must not print as the limit (1.0000001 is not "1.000000"), and NaN and
infinities print as such. */
inline std::string toText(double x) {
    char text[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x) break;
    }
    return text;  // NaN never compares equal: printed at 17 digits, as "nan"
}

}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_NUMBER_TEXT_H_
