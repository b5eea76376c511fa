#include <iostream>
#include <string_view>

#include "brepscope/kernel/version.hpp"
#include "demo.hpp"

namespace {

constexpr std::string_view kUsage = R"(usage: brepscope <command> [options]

commands:
  demo          run a short self-check of the geometry kernel
  --version     print the version
  --help        print this help
)";

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << kUsage;
        return 2;
    }
    const std::string_view cmd = argv[1];
    if (cmd == "--version" || cmd == "version") {
        std::cout << "brepscope " << brepscope::version() << "\n";
        return 0;
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::cout << kUsage;
        return 0;
    }
    if (cmd == "demo") {
        return brepscope::cli::run_demo(std::cout);
    }
    std::cerr << "brepscope: unknown command '" << cmd << "'\n" << kUsage;
    return 2;
}
