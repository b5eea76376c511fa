#pragma once

// Shared helpers of the topology tests.

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "brepscope/kernel/topology/topology.hpp"

namespace topo_test {

using namespace brepscope;
using namespace brepscope::topology;

inline std::string describe(const std::vector<Diagnostic>& ds) {
    std::ostringstream os;
    for (const Diagnostic& d : ds) {
        os << format(d) << '\n';
    }
    return os.str();
}

/// A frame that is neither the world frame nor axis-aligned.
inline Frame tilted_frame() {
    return Frame(Point3(1.0, -2.0, 0.5), Vector3(0.3, -0.4, 0.866), Vector3(1.0, 0.2, 0.1));
}

/// The rigid turn by `angle` about the z axis of `f` (through its origin).
inline Transform turn_about(const Frame& f, double angle) {
    return Eigen::Translation3d(f.origin()) * Eigen::AngleAxisd(angle, f.z()) *
           Eigen::Translation3d(-f.origin());
}

inline Tolerance test_tolerance() {
    return Tolerance(1e-7, 1e-9, 1e-9);
}

#define REQUIRE_VALID(model, tol)                                     \
    do {                                                              \
        const auto diags_ = ::brepscope::topology::check(model, tol); \
        INFO(::topo_test::describe(diags_));                          \
        REQUIRE(diags_.empty());                                      \
    } while (false)

#define REQUIRE_STRUCTURE(model)                                           \
    do {                                                                   \
        const auto diags_ = ::brepscope::topology::check_structure(model); \
        INFO(::topo_test::describe(diags_));                               \
        REQUIRE(diags_.empty());                                           \
    } while (false)

}  // namespace topo_test
