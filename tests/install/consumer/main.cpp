#include <cstdio>

#include <brepscope/kernel/arc_length.hpp>
#include <brepscope/kernel/version.hpp>

int main() {
    const brepscope::Curve c = brepscope::Circle(brepscope::Frame(), 1.0);
    std::printf("consumer: circle length %.12f (brepscope %s)\n", brepscope::length(c),
                std::string(brepscope::version()).c_str());
    return 0;
}
