#pragma once

#include <ostream>

namespace brepscope::cli {

/// `brepscope demo`: a short self-check of the geometry kernel that prints measured values
/// next to their closed forms. Returns the process exit code.
int run_demo(std::ostream& out);

}  // namespace brepscope::cli
