#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "complexity/complexity_combination.hpp"
#include "complexity/inverse_topology_count.hpp"
#include "complexity/rank_correlation.hpp"

using namespace brepscope::analysis;

namespace {
// Tables 2 and 3 of the complexity paper: the 24 test parts (time to mesh in minutes,
// B1..B3, N1..N5). Facts from the paper, used to check the combination code.
struct PaperRow {
    int part;
    double time;
    double b1, b2, b3;
    std::size_t n1, n2, n3, n4, n5;
};
const std::vector<PaperRow> kPaper = {
    {1, 813, 0.044323607, 0.021336, 0, 2, 17, 9, 23, 30},
    {2, 39, 0.028339818, 0.8, 0, 0, 0, 0, 4, 0},
    {3, 579, 0.089935065, 0.000964, 0, 5, 8, 2, 5, 16},
    {4, 327, 0.061111111, 0.038482, 0, 10, 2, 6, 5, 0},
    {5, 114, 0.1875, 0.56875, 0.419355, 4, 4, 0, 3, 0},
    {6, 0.17, 0.146320346, 1, 0, 0, 0, 0, 0, 0},
    {7, 2, 1, 0.95, 0, 1, 0, 0, 0, 0},
    {8, 369, 0.052859421, 0.08, 0, 6, 1, 11, 12, 2},
    {9, 15, 0.17375, 0.545189, 0, 4, 2, 0, 1, 0},
    {10, 102, 0.203917051, 0.428571, 0, 2, 12, 0, 0, 8},
    {11, 2.5, 0.348484848, 1, 0, 1, 0, 0, 0, 0},
    {12, 23, 0.136090226, 0.000237, 0.75, 1, 0, 0, 0, 0},
    {13, 273, 0.059738458, 0.026286, 0, 6, 2, 0, 11, 4},
    {14, 719, 0.019699932, 0.011189, 0, 42, 15, 0, 50, 30},
    {15, 18, 0.070211039, 0.8, 0, 13, 0, 0, 0, 0},
    {16, 0.083, 1, 1, 1, 0, 0, 0, 0, 0},
    {17, 0.083, 1, 1, 0.4, 0, 0, 0, 0, 0},
    {18, 36, 0.158004158, 0.486486, 0, 1, 0, 0, 3, 0},
    {19, 146, 0.049500958, 0.041284, 0, 0, 2, 0, 13, 0},
    {20, 425.5, 0.049331551, 0.030319, 0, 3, 13, 0, 11, 10},
    {21, 0.017, 0.529411765, 1, 0, 0, 0, 0, 0, 0},
    {22, 0.083, 1, 1, 0, 0, 0, 0, 0, 0},
    {23, 58, 0.055927835, 0.031253, 0.497908, 0, 0, 0, 18, 0},
    {24, 13.5, 0.366666667, 0.8, 0.571429, 0, 0, 0, 0, 0},
};

Complexity complexity_of(const PaperRow& r) {
    // In Table 2 a sweep-detection value of exactly 1 is the "sweepable" outcome.
    BaseMetrics b{r.b1, r.b2, r.b3, r.b2 >= 1.0};
    return combine(b, NegativeMetrics{r.n1, r.n2, r.n3, r.n4, r.n5});
}
}  // namespace

TEST_CASE("Algorithm 3 steps the Cartesian-edges weight", "[complexity]") {
    CHECK(cartesian_edges_weight(0.0) == 0.0);
    CHECK(cartesian_edges_weight(0.399999) == 0.0);
    CHECK(cartesian_edges_weight(0.4) == 0.1);
    CHECK(cartesian_edges_weight(0.499999) == 0.1);
    CHECK(cartesian_edges_weight(0.5) == 0.2);
    CHECK(cartesian_edges_weight(0.6) == 0.6);
    CHECK(cartesian_edges_weight(1.0) == 0.6);
}

TEST_CASE("inverse topology count, Eq. (3)-(4)", "[complexity]") {
    CHECK(inverse_topology_count(6, 12) == 1.0);  // a box
    CHECK(inverse_topology_count(3, 2) == 1.0);   // 6/F + 12/E > 2: clamped
    CHECK(inverse_topology_count(10, 0) == 1.0);  // no edges (a sphere)
    CHECK(inverse_topology_count(12, 24) == Approx(0.5));
    CHECK(inverse_topology_count(60, 150) == Approx((0.1 + 0.08) / 2));
    // Table 2, part 5: 0.1875 = (6/F + 12/E)/2 with F = 24, E = 48.
    CHECK(inverse_topology_count(24, 48) == Approx(0.25));
    CHECK(inverse_topology_count(48, 96) == Approx(0.125));
}

TEST_CASE("the combination reproduces the paper's worked example and all 24 rows", "[complexity]") {
    // Part 1, worked out in the paper: C = 0.0151003607 / 82² = 2.24574e-6.
    const Complexity c1 = complexity_of(kPaper[0]);
    CHECK(c1.weighted_base == Approx(0.0151003607).epsilon(1e-9));
    CHECK(c1.negative_sum == 81);
    CHECK(c1.c == Approx(2.24574e-6).epsilon(1e-5));
    CHECK(c1.log10_c == Approx(std::log10(2.24574e-6)).epsilon(1e-6));
    CHECK(complexity_of(kPaper[11]).c == Approx(0.115932).epsilon(1e-5));
    CHECK(complexity_of(kPaper[13]).c == Approx(3.97211e-7).epsilon(1e-5));
    CHECK(complexity_of(kPaper[23]).c == Approx(0.550952).epsilon(1e-5));
    for (const PaperRow& r : kPaper) {
        INFO("part " << r.part);
        const Complexity c = complexity_of(r);
        const bool sweepable = r.part == 6 || r.part == 11 || r.part == 16 || r.part == 17 ||
                               r.part == 21 || r.part == 22;
        CHECK((c.c == 1.0) == sweepable);
        CHECK(c.c > 0.0);
        CHECK(c.c <= 1.0);
    }
}

TEST_CASE("C orders the 24 parts against time to mesh with Spearman -0.962", "[complexity]") {
    std::vector<double> c, t;
    for (const PaperRow& r : kPaper) {
        c.push_back(complexity_of(r).c);
        t.push_back(r.time);
    }
    CHECK(spearman(c, t) == Approx(-0.962).margin(5e-4));
}

TEST_CASE("fractional ranks and Spearman correlation", "[statistics]") {
    const std::vector<double> v = {10, 20, 20, 5, 30};
    CHECK(fractional_ranks(v) == std::vector<double>{2, 3.5, 3.5, 1, 5});
    const std::vector<double> x = {1, 2, 3, 4, 5}, y = {5, 6, 7, 8, 7};
    CHECK(spearman(x, x) == Approx(1.0));
    CHECK(spearman(x, std::vector<double>{9, 7, 5, 3, 1}) == Approx(-1.0));
    CHECK(spearman(x, y) == Approx(0.820782681).epsilon(1e-8));  // with a tie
    CHECK(std::isnan(spearman(x, std::vector<double>{1, 1, 1, 1, 1})));
    CHECK(std::isnan(spearman(x, std::vector<double>{1, 2})));
}
