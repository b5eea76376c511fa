#pragma once

// Running one of the CLI's commands in process, as the command tests do.

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace cli_test {

/// A committed fixture's STEP file (BREPSCOPE_SOURCE_DIR overrides the source tree).
inline std::filesystem::path fixture_file(const std::string& name) {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path root = src ? src : BREPSCOPE_TEST_SOURCE_DIR;
    return root / "fixtures" / "step" / (name + ".step");
}

struct Run {
    int rc = 0;
    std::string out, err;
};

/// `command(args, out, err)`, with what it printed.
using Command = int (*)(std::span<const std::string_view>, std::ostream&, std::ostream&);
inline Run run_command(Command command, const std::vector<std::string>& args) {
    const std::vector<std::string_view> views(args.begin(), args.end());
    std::ostringstream out, err;
    Run r;
    r.rc = command(views, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

}  // namespace cli_test
