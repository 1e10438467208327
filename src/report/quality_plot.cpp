// quality_plot.cpp - see quality_plot.h.
#include "quality_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "error.h"
#include "markup.h"

namespace hexnode {

namespace {

constexpr double kBin = 0.05;                          // bin width
constexpr double kWidth = 760, kHeight = 420;          // the picture
constexpr double kLeft = 70, kRight = 20, kTop = 50, kBottom = 60;
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};

/// A round step for an axis reaching `top`: 1, 2 or 5 times a power of ten,
/// with 4 to 10 steps.
double tick_step(double top) {
    const double raw = std::max(top, 1.0) / 5;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return std::max(1.0, m * p);
    return 10 * p;
}

std::string num(double x, const char* fmt = "%.4g") {
    char b[32];
    std::snprintf(b, sizeof b, fmt, x);
    return b;
}

}  // namespace

void write_quality_histogram_svg(std::ostream& out, const std::vector<QualitySeries>& series, const std::string& title) {
    if (series.empty()) throw InputError("a quality histogram needs at least one mesh");
    double lo = 0;
    for (const auto& s : series) {
        if (s.values.empty()) throw InputError("the series \"" + s.label + "\" has no hexes");
        for (double v : s.values) {
            if (!(v >= -1 && v <= 1)) throw InputError("the series \"" + s.label + "\" has a scaled Jacobian outside [-1, 1]: " + num(v));
            lo = std::min(lo, v);
        }
    }
    if (lo < 0) lo = std::floor(lo / kBin) * kBin;  // a bin edge at or below every value
    const int bins = static_cast<int>(std::lround((1 - lo) / kBin));
    std::vector<std::vector<long>> counts(series.size(), std::vector<long>(static_cast<size_t>(bins), 0));
    long top = 1;
    for (size_t s = 0; s < series.size(); ++s)
        for (double v : series[s].values) {
            const int b = std::clamp(static_cast<int>(std::floor((v - lo) / kBin)), 0, bins - 1);
            top = std::max(top, ++counts[s][static_cast<size_t>(b)]);
        }
    const double step = tick_step(static_cast<double>(top));
    const double ymax = std::ceil(static_cast<double>(top) / step) * step;
    const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
    auto X = [&](double v) { return kLeft + (v - lo) / (1 - lo) * pw; };
    auto Y = [&](double c) { return kTop + ph - c / ymax * ph; };

    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " "
        << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(title) << "</text>\n";
    if (lo < 0)  // inverted hexes: the left of 0 shaded
        out << "<rect x=\"" << X(lo) << "\" y=\"" << kTop << "\" width=\"" << X(0) - X(lo) << "\" height=\"" << ph << "\" fill=\"#fde0e0\"/>\n"
            << "<text x=\"" << (X(lo) + X(0)) / 2 << "\" y=\"" << kTop + 14 << "\" text-anchor=\"middle\" fill=\"#b00\">inverted</text>\n";
    // Grid and axes.
    for (double c = 0; c <= ymax + 1e-9; c += step) {
        out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << Y(c) << "\" y2=\"" << Y(c) << "\" stroke=\"#ddd\"/>\n";
        out << "<text x=\"" << kLeft - 6 << "\" y=\"" << Y(c) + 4 << "\" text-anchor=\"end\">" << num(c, "%.0f") << "</text>\n";
    }
    for (int t = static_cast<int>(std::ceil(lo * 10 - 1e-9)); t <= 10; ++t) {
        const double v = t / 10.0;
        out << "<line x1=\"" << X(v) << "\" x2=\"" << X(v) << "\" y1=\"" << kTop + ph << "\" y2=\"" << kTop + ph + 5 << "\" stroke=\"black\"/>\n";
        out << "<text x=\"" << X(v) << "\" y=\"" << kTop + ph + 18 << "\" text-anchor=\"middle\">" << num(v, "%.1f") << "</text>\n";
    }
    out << "<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kHeight - 22 << "\" text-anchor=\"middle\">scaled Jacobian (8 corners; bins of "
        << kBin << ")</text>\n";
    out << "<text transform=\"translate(18 " << kTop + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">hexes</text>\n";
    // Bars: in each bin the series side by side.
    const double bw = pw / bins, gap = bw * 0.12, sw = (bw - 2 * gap) / static_cast<double>(series.size());
    for (size_t s = 0; s < series.size(); ++s) {
        out << "<g fill=\"" << kColours[s % 5] << "\">\n";
        for (int b = 0; b < bins; ++b) {
            const long c = counts[s][static_cast<size_t>(b)];
            if (!c) continue;
            out << "<rect x=\"" << num(kLeft + b * bw + gap + static_cast<double>(s) * sw, "%.2f") << "\" y=\"" << num(Y(static_cast<double>(c)), "%.2f")
                << "\" width=\"" << num(sw, "%.2f") << "\" height=\"" << num(Y(0) - Y(static_cast<double>(c)), "%.2f") << "\"><title>"
                << xml_escape(series[s].label) << ": " << c << " hexes in [" << num(lo + b * kBin, "%.2f") << ", " << num(lo + (b + 1) * kBin, "%.2f")
                << ")</title></rect>\n";
        }
        out << "</g>\n";
    }
    out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << Y(0) << "\" y2=\"" << Y(0) << "\" stroke=\"black\"/>\n";
    out << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft << "\" y1=\"" << kTop << "\" y2=\"" << Y(0) << "\" stroke=\"black\"/>\n";
    // Legend, top left: each series' hexes, minimum and mean.
    for (size_t s = 0; s < series.size(); ++s) {
        const auto& v = series[s].values;
        double sum = 0;
        for (double x : v) sum += x;
        const double y = kTop + 12 + 18 * static_cast<double>(s) + (lo < 0 ? 18 : 0);
        out << "<rect x=\"" << kLeft + 12 << "\" y=\"" << y - 10 << "\" width=\"12\" height=\"12\" fill=\"" << kColours[s % 5] << "\"/>\n";
        out << "<text x=\"" << kLeft + 30 << "\" y=\"" << y << "\">" << xml_escape(series[s].label) << ": " << v.size() << " hexes, min "
            << num(*std::min_element(v.begin(), v.end()), "%.4f") << ", mean " << num(sum / static_cast<double>(v.size()), "%.4f") << "</text>\n";
    }
    out << "</svg>\n";
}

}  // namespace hexnode
