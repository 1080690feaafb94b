// rpv-bench-quality: a small hand-written SVG scatter/line plot (the
// trade-off curve of the sweep, with the peers' points).
#pragma once

#include <string>
#include <vector>

namespace rpv_bench
{
/** One set of points; `tags` (optional, one per point) are written beside
 * the points. */
struct PlotSeries
{
	std::string label;
	std::string colour = "#1f77b4";
	std::vector<double> x, y;
	std::vector<std::string> tags;
	bool connect = true;  //!< draw a polyline through the points
	enum class Marker
	{
		Circle,
		Square,
		Triangle,
		Diamond
	} marker = Marker::Circle;
};

/** One chart: axes, grid, legend. */
struct PlotPanel
{
	std::string title, x_label, y_label;
	bool log_x = true;
	std::vector<PlotSeries> series;
};

/** An SVG document with the panels side by side. NaN / non-positive (log
 * axis) points are skipped. */
std::string svgPlot(const std::vector<PlotPanel>& panels, const std::string& title);

}  // namespace rpv_bench
