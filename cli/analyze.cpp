#include "analyze.hpp"

#include "complexity.hpp"

namespace brepscope::cli {

int run_analyze(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    const auto o = parse_complexity_args(args, "analyze", err);
    return o ? run_complexity_files(*o, true, out, err) : 2;
}

}  // namespace brepscope::cli
