// Which source this binary was built from, for `rdopt --version` and the
// "made_by" field of the result files it writes.
#pragma once

#include <string>

namespace rdopt::cli {

/// The source tree's short commit at build time ("+changes" when tracked
/// files differed from it; "unknown" when built outside git).
const char* build_commit();

/// "rdopt 0.1.0 (commit 6126686)": the program, its version and build_commit().
std::string build_description();

}  // namespace rdopt::cli
