// quality_plot.h - the histogram of hex quality as an SVG picture
// (quality --plot, decompose --plot): one or more meshes' scaled Jacobians
// on the same axes, so that a decomposition's input and output compare at
// a glance.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace hexnode {

struct QualitySeries {
    std::string label;           ///< "input", "decomposed", a file name
    std::vector<double> values;  ///< one scaled Jacobian per hex, in [-1, 1]
};

/// The histogram: bins of width 0.05 from 0 (or from below the smallest
/// value, where hexes are inverted, with the inverted side shaded) to 1,
/// the series' bars side by side in each bin, hexes on the vertical axis,
/// a legend with each series' hexes, minimum and mean, and `title` above.
/// Throws InputError for no series, an empty series or a value outside
/// [-1, 1] (NaN included). Cost O(values).
void write_quality_histogram_svg(std::ostream& out, const std::vector<QualitySeries>& series, const std::string& title);

}  // namespace hexnode
