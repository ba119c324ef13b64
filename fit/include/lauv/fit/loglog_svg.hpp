// A log-log figure as SVG text, for the Allan deviation (fit-noise): axes
// with a grid at every decade, labelled, and one polyline per series (solid
// for measured curves, dashed for fitted lines), with a legend. Our own
// small writer: plain SVG 1.1, no dependency.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace lauv::fit {

struct LogLogSeries {
  std::string label;
  std::string colour;  // an SVG colour ("#1f77b4")
  bool dashed = false;
  std::vector<std::pair<double, double>> points;  // (x, y); points ≤ 0 are left out
};

/// Throws std::invalid_argument if no series has a positive point.
std::string loglog_svg(const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::vector<LogLogSeries>& series);

}  // namespace lauv::fit
