#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace brepscope::bench {

namespace {

// Colour-blind-safe palette (Okabe–Ito), cycled.
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr int kMarginLeft = 80, kMarginRight = 230, kMarginTop = 48, kMarginBottom = 62;

std::string escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string fmt(const char* format, double a) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, a);
    return buf;
}

std::string coord(double x, double y) {
    return fmt("%.1f", x) + "," + fmt("%.1f", y);
}

// The decades [lo, hi] (powers of ten) holding every value.
std::pair<int, int> decades(double min, double max) {
    int lo = static_cast<int>(std::floor(std::log10(min)));
    int hi = static_cast<int>(std::ceil(std::log10(max)));
    if (hi <= lo)
        hi = lo + 1;
    return {lo, hi};
}

std::string power_of_ten_label(int k) {
    return "10<tspan dy=\"-7\" font-size=\"10\">" + std::to_string(k) + "</tspan>";
}

}  // namespace

std::string svg_log_log_plot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
    double xmin = std::numeric_limits<double>::infinity(), xmax = 0.0;
    double ymin = std::numeric_limits<double>::infinity(), ymax = 0.0;
    for (const PlotSeries& s : series)
        for (const auto& [x, y] : s.points)
            if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) {
                xmin = std::min(xmin, x);
                xmax = std::max(xmax, x);
                ymin = std::min(ymin, y);
                ymax = std::max(ymax, y);
            }
    if (!(xmax > 0)) {  // nothing to draw: unit decades
        xmin = ymin = 1.0;
        xmax = ymax = 10.0;
    }
    const auto [xlo, xhi] = decades(xmin, xmax);
    const auto [ylo, yhi] = decades(ymin, ymax);
    const double w = options.width - kMarginLeft - kMarginRight;
    const double h = options.height - kMarginTop - kMarginBottom;
    const auto px = [&](double x) { return kMarginLeft + (std::log10(x) - xlo) / (xhi - xlo) * w; };
    const auto py = [&](double y) {
        return kMarginTop + h - (std::log10(y) - ylo) / (yhi - ylo) * h;
    };

    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                      std::to_string(options.width) + "\" height=\"" +
                      std::to_string(options.height) + "\" viewBox=\"0 0 " +
                      std::to_string(options.width) + " " + std::to_string(options.height) +
                      "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text x=\"" + fmt("%.1f", kMarginLeft + w / 2) +
           "\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">" + escaped(options.title) +
           "</text>\n";

    // Grid: decades solid, 2..9 faint.
    for (int k = xlo; k <= xhi; ++k)
        for (int m = 1; m <= (k < xhi ? 9 : 1); ++m) {
            const double x = px(m * std::pow(10.0, k));
            svg += "<line x1=\"" + fmt("%.1f", x) + "\" y1=\"" + fmt("%.1f", kMarginTop * 1.0) +
                   "\" x2=\"" + fmt("%.1f", x) + "\" y2=\"" + fmt("%.1f", kMarginTop + h) +
                   "\" stroke=\"" + (m == 1 ? "#bbbbbb" : "#eeeeee") + "\"/>\n";
            if (m == 1)
                svg += "<text x=\"" + fmt("%.1f", x) + "\" y=\"" +
                       fmt("%.1f", kMarginTop + h + 20) + "\" text-anchor=\"middle\">" +
                       power_of_ten_label(k) + "</text>\n";
        }
    for (int k = ylo; k <= yhi; ++k)
        for (int m = 1; m <= (k < yhi ? 9 : 1); ++m) {
            const double y = py(m * std::pow(10.0, k));
            svg += "<line x1=\"" + fmt("%.1f", kMarginLeft * 1.0) + "\" y1=\"" + fmt("%.1f", y) +
                   "\" x2=\"" + fmt("%.1f", kMarginLeft + w) + "\" y2=\"" + fmt("%.1f", y) +
                   "\" stroke=\"" + (m == 1 ? "#bbbbbb" : "#eeeeee") + "\"/>\n";
            if (m == 1)
                svg += "<text x=\"" + fmt("%.1f", kMarginLeft - 8.0) + "\" y=\"" +
                       fmt("%.1f", y + 4) + "\" text-anchor=\"end\">" + power_of_ten_label(k) +
                       "</text>\n";
        }
    svg += "<rect x=\"" + std::to_string(kMarginLeft) + "\" y=\"" + std::to_string(kMarginTop) +
           "\" width=\"" + fmt("%.1f", w) + "\" height=\"" + fmt("%.1f", h) +
           "\" fill=\"none\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + fmt("%.1f", kMarginLeft + w / 2) + "\" y=\"" +
           fmt("%.1f", options.height - 16.0) + "\" text-anchor=\"middle\">" +
           escaped(options.x_label) + "</text>\n";
    svg += "<text transform=\"translate(22," + fmt("%.1f", kMarginTop + h / 2) +
           ") rotate(-90)\" text-anchor=\"middle\">" + escaped(options.y_label) + "</text>\n";

    for (std::size_t i = 0; i < series.size(); ++i) {
        const PlotSeries& s = series[i];
        const std::string colour = kColours[i % std::size(kColours)];
        std::string line;
        double sxmin = std::numeric_limits<double>::infinity(), sxmax = 0.0;
        for (const auto& [x, y] : s.points) {
            if (!(x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)))
                continue;
            line += (line.empty() ? "" : " ") + coord(px(x), py(y));
            svg += "<circle cx=\"" + fmt("%.1f", px(x)) + "\" cy=\"" + fmt("%.1f", py(y)) +
                   "\" r=\"3\" fill=\"" + colour + "\"/>\n";
            sxmin = std::min(sxmin, x);
            sxmax = std::max(sxmax, x);
        }
        if (!line.empty())
            svg += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"" + colour +
                   "\" stroke-width=\"1.5\"/>\n";
        if (s.fit && sxmax > sxmin) {
            const auto f = [&](double x) {
                return s.fit->coefficient * std::pow(x, s.fit->exponent);
            };
            svg += "<line x1=\"" + fmt("%.1f", px(sxmin)) + "\" y1=\"" + fmt("%.1f", py(f(sxmin))) +
                   "\" x2=\"" + fmt("%.1f", px(sxmax)) + "\" y2=\"" + fmt("%.1f", py(f(sxmax))) +
                   "\" stroke=\"" + colour + "\" stroke-dasharray=\"6,4\" stroke-width=\"1\"/>\n";
        }
        const double ly = kMarginTop + 14.0 + 20.0 * static_cast<double>(i);
        const double lx = kMarginLeft + w + 14.0;
        svg += "<line x1=\"" + fmt("%.1f", lx) + "\" y1=\"" + fmt("%.1f", ly) + "\" x2=\"" +
               fmt("%.1f", lx + 22) + "\" y2=\"" + fmt("%.1f", ly) + "\" stroke=\"" + colour +
               "\" stroke-width=\"2\"/>\n";
        std::string label = s.label;
        if (s.fit)
            label += fmt(" (k = %.2f)", s.fit->exponent);
        svg += "<text x=\"" + fmt("%.1f", lx + 28) + "\" y=\"" + fmt("%.1f", ly + 4) + "\">" +
               escaped(label) + "</text>\n";
    }
    svg += "</svg>\n";
    return svg;
}

}  // namespace brepscope::bench
