// The scaling program's power-law fit and SVG plot.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "power_law.hpp"
#include "svg_plot.hpp"

using namespace brepscope::bench;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1))
        ++n;
    return n;
}

}  // namespace

TEST_CASE("fit_power_law recovers the exponent and coefficient of exact data") {
    std::vector<std::pair<double, double>> pts;
    for (const double x : {10.0, 30.0, 100.0, 1000.0, 1e4})
        pts.emplace_back(x, 3.0 * std::pow(x, 1.5));
    const auto fit = fit_power_law(pts);
    REQUIRE(fit);
    CHECK(fit->exponent == Approx(1.5).epsilon(1e-12));
    CHECK(fit->coefficient == Approx(3.0).epsilon(1e-10));

    std::vector<std::pair<double, double>> quadratic = {{1, 1}, {2, 4}, {4, 16}, {8, 64}};
    CHECK(fit_power_law(quadratic)->exponent == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("fit_power_law ignores unusable points and needs two distinct sizes") {
    CHECK_FALSE(fit_power_law({}));
    CHECK_FALSE(fit_power_law({{10, 1}, {10, 2}}));           // one size only
    CHECK_FALSE(fit_power_law({{10, 1}, {0, 2}, {20, -1}}));  // one usable point
    const auto fit = fit_power_law({{10, 1}, {100, 10}, {0, 5}, {1000, 0}, {1000, 100}});
    REQUIRE(fit);
    CHECK(fit->exponent == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("svg_log_log_plot draws each series on decade axes, deterministically") {
    PlotSeries a{
        "hole plate: import", {{10, 1e-4}, {100, 1e-3}, {1000, 1e-2}}, PowerLaw{1e-5, 1.0}};
    PlotSeries b{"a<b & \"c\"", {{20, 2e-4}, {200, 5e-3}}, std::nullopt};
    const PlotOptions options{"title", "faces", "seconds", 860, 560};
    const std::string svg = svg_log_log_plot({a, b}, options);

    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"860\" height=\"560\"", 0) ==
          0);
    CHECK(svg.ends_with("</svg>\n"));
    CHECK(svg == svg_log_log_plot({a, b}, options));
    CHECK(count(svg, "<polyline") == 2);
    CHECK(count(svg, "<circle") == 5);
    CHECK(count(svg, "stroke-dasharray") == 1);  // only the fitted series has a law
    CHECK(svg.find("hole plate: import (k = 1.00)") != std::string::npos);
    CHECK(svg.find("a&lt;b &amp; &quot;c&quot;") != std::string::npos);
    CHECK(svg.find("a<b") == std::string::npos);
    // x spans the decades 10^1 … 10^3 and y 10^-4 … 10^-2: the first point of `a` is the
    // plot's bottom-left corner (left margin 80, top margin 48 + height 450).
    CHECK(svg.find("<circle cx=\"80.0\" cy=\"498.0\"") != std::string::npos);
    // and its last point the top-right corner (860 − 230 right margin).
    CHECK(svg.find("<circle cx=\"630.0\" cy=\"48.0\"") != std::string::npos);
}

TEST_CASE("svg_log_log_plot with nothing to draw is still a valid picture") {
    const std::string svg = svg_log_log_plot({PlotSeries{"empty", {{0, 1}, {-1, 2}}, {}}}, {});
    CHECK(svg.ends_with("</svg>\n"));
    CHECK(count(svg, "<circle") == 0);
    CHECK(count(svg, "<polyline") == 0);
}
