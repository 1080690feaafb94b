#include "plot.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace rpv_bench
{
namespace
{
constexpr double kPanelW = 560, kPanelH = 420;
constexpr double kLeft = 64, kRight = 20, kTop = 36, kBottom = 52;

std::string esc(const std::string& s)
{
	std::string o;
	for (char c : s)
	{
		if (c == '<') o += "&lt;";
		else if (c == '>') o += "&gt;";
		else if (c == '&') o += "&amp;";
		else o += c;
	}
	return o;
}

std::string num(double v, int prec = 4)
{
	if (std::abs(v) < 1e-12) v = 0;	// no "-0" tick
	std::ostringstream o;
	o << std::setprecision(prec) << v;
	return o.str();
}

/** Maps data to panel pixels. */
struct Axes
{
	bool log_x = true;
	double x0 = 0, x1 = 1, y0 = 0, y1 = 1;	// data range (log10 for a log x)
	double px(double x) const
	{
		const double v = log_x ? std::log10(x) : x;
		return kLeft + (v - x0) / (x1 - x0) * (kPanelW - kLeft - kRight);
	}
	double py(double y) const { return kPanelH - kBottom - (y - y0) / (y1 - y0) * (kPanelH - kTop - kBottom); }
	bool usable(double x, double y) const { return std::isfinite(x) && std::isfinite(y) && (!log_x || x > 0); }
};

/** A "nice" tick step (1, 2 or 5 times a power of ten) for a range. */
double niceStep(double range, int target)
{
	const double raw = range / target, p = std::pow(10.0, std::floor(std::log10(raw)));
	for (double m : {1.0, 2.0, 5.0, 10.0})
		if (raw <= m * p) return m * p;
	return 10 * p;
}

Axes fitAxes(const PlotPanel& panel)
{
	Axes a;
	a.log_x = panel.log_x;
	double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
	for (const auto& s : panel.series)
		for (size_t i = 0; i < s.x.size(); i++)
		{
			if (!a.usable(s.x[i], s.y[i])) continue;
			const double v = a.log_x ? std::log10(s.x[i]) : s.x[i];
			xmin = std::min(xmin, v), xmax = std::max(xmax, v);
			ymin = std::min(ymin, s.y[i]), ymax = std::max(ymax, s.y[i]);
		}
	if (xmin > xmax) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
	const double dx = std::max(xmax - xmin, a.log_x ? 0.3 : 1.0), dy = std::max(ymax - ymin, 0.02);
	a.x0 = xmin - 0.08 * dx, a.x1 = xmax + 0.08 * dx;
	a.y0 = ymin - 0.1 * dy, a.y1 = ymax + 0.1 * dy;
	return a;
}

void drawAxes(std::ostringstream& o, const PlotPanel& panel, const Axes& a)
{
	const double L = kLeft, R = kPanelW - kRight, T = kTop, B = kPanelH - kBottom;
	o << "<rect x='" << L << "' y='" << T << "' width='" << R - L << "' height='" << B - T
	  << "' fill='white' stroke='#444'/>\n";
	// y ticks
	const double ys = niceStep(a.y1 - a.y0, 6);
	for (double y = std::ceil(a.y0 / ys) * ys; y <= a.y1 + 1e-12; y += ys)
	{
		const double p = a.py(y);
		o << "<line x1='" << L << "' y1='" << p << "' x2='" << R << "' y2='" << p << "' stroke='#ddd'/>\n"
		  << "<text x='" << L - 6 << "' y='" << p + 4 << "' text-anchor='end'>" << num(y, 3) << "</text>\n";
	}
	// x ticks: 1-2-5 per decade on a log axis
	std::vector<double> xt;
	if (a.log_x)
	{
		// 1-2-5 per decade; every integer multiple on a range under a decade
		const bool narrow = a.x1 - a.x0 < 1.0;
		for (int e = int(std::floor(a.x0)); e <= int(std::ceil(a.x1)); e++)
			for (double m = 1; m < 10; m++)
			{
				if (!narrow && m != 1 && m != 2 && m != 5) continue;
				const double v = m * std::pow(10.0, e);
				if (std::log10(v) >= a.x0 && std::log10(v) <= a.x1) xt.push_back(v);
			}
	}
	else
	{
		const double xs = niceStep(a.x1 - a.x0, 6);
		for (double x = std::ceil(a.x0 / xs) * xs; x <= a.x1 + 1e-12; x += xs) xt.push_back(x);
	}
	for (double x : xt)
	{
		const double p = a.px(x);
		o << "<line x1='" << p << "' y1='" << T << "' x2='" << p << "' y2='" << B << "' stroke='#ddd'/>\n"
		  << "<text x='" << p << "' y='" << B + 16 << "' text-anchor='middle'>" << num(x, 4) << "</text>\n";
	}
	o << "<text x='" << (L + R) / 2 << "' y='" << kPanelH - 12 << "' text-anchor='middle'>" << esc(panel.x_label)
	  << (a.log_x ? " (log scale)" : "") << "</text>\n"
	  << "<text transform='translate(16," << (T + B) / 2 << ") rotate(-90)' text-anchor='middle'>"
	  << esc(panel.y_label) << "</text>\n"
	  << "<text x='" << (L + R) / 2 << "' y='22' text-anchor='middle' font-weight='bold'>" << esc(panel.title)
	  << "</text>\n";
}

void drawMarker(std::ostringstream& o, PlotSeries::Marker m, double x, double y, const std::string& c)
{
	const double r = 5;
	o << "<path fill='" << c << "' stroke='black' stroke-width='0.6' d='";
	switch (m)
	{
		case PlotSeries::Marker::Circle:
			o << "M" << x - r << "," << y << " a" << r << "," << r << " 0 1,0 " << 2 * r << ",0 a" << r << "," << r
			  << " 0 1,0 " << -2 * r << ",0";
			break;
		case PlotSeries::Marker::Square:
			o << "M" << x - r << "," << y - r << " h" << 2 * r << " v" << 2 * r << " h" << -2 * r << " z";
			break;
		case PlotSeries::Marker::Triangle:
			o << "M" << x << "," << y - r * 1.2 << " L" << x + r << "," << y + r * 0.8 << " L" << x - r << ","
			  << y + r * 0.8 << " z";
			break;
		case PlotSeries::Marker::Diamond:
			o << "M" << x << "," << y - r * 1.3 << " L" << x + r << "," << y << " L" << x << "," << y + r * 1.3
			  << " L" << x - r << "," << y << " z";
			break;
	}
	o << "'/>\n";
}

void drawSeries(std::ostringstream& o, const PlotSeries& s, const Axes& a)
{
	if (s.connect)
	{
		o << "<polyline fill='none' stroke='" << s.colour << "' stroke-width='1.8' points='";
		for (size_t i = 0; i < s.x.size(); i++)
			if (a.usable(s.x[i], s.y[i])) o << a.px(s.x[i]) << "," << a.py(s.y[i]) << " ";
		o << "'/>\n";
	}
	for (size_t i = 0; i < s.x.size(); i++)
	{
		if (!a.usable(s.x[i], s.y[i])) continue;
		drawMarker(o, s.marker, a.px(s.x[i]), a.py(s.y[i]), s.colour);
		if (i < s.tags.size() && !s.tags[i].empty())
			o << "<text x='" << a.px(s.x[i]) + 7 << "' y='" << a.py(s.y[i]) - 7 << "' font-size='10' fill='#333'>"
			  << esc(s.tags[i]) << "</text>\n";
	}
}

void drawLegend(std::ostringstream& o, const PlotPanel& panel)
{
	double y = kTop + 16;
	for (const auto& s : panel.series)
	{
		drawMarker(o, s.marker, kLeft + 14, y - 4, s.colour);
		o << "<text x='" << kLeft + 26 << "' y='" << y << "'>" << esc(s.label) << "</text>\n";
		y += 17;
	}
}
}  // namespace

std::string svgPlot(const std::vector<PlotPanel>& panels, const std::string& title)
{
	std::ostringstream o;
	o << std::setprecision(6);
	const double W = kPanelW * double(std::max<size_t>(1, panels.size())), H = kPanelH + 30;
	o << "<?xml version='1.0' encoding='UTF-8'?>\n"
	  << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << " "
	  << H << "' font-family='sans-serif' font-size='12'>\n"
	  << "<rect width='100%' height='100%' fill='#fafafa'/>\n"
	  << "<text x='" << W / 2 << "' y='20' text-anchor='middle' font-size='15' font-weight='bold'>" << esc(title)
	  << "</text>\n";
	for (size_t k = 0; k < panels.size(); k++)
	{
		const Axes a = fitAxes(panels[k]);
		o << "<g transform='translate(" << kPanelW * double(k) << ",30)'>\n";
		drawAxes(o, panels[k], a);
		for (const auto& s : panels[k].series) drawSeries(o, s, a);
		drawLegend(o, panels[k]);
		o << "</g>\n";
	}
	o << "</svg>\n";
	return o.str();
}

}  // namespace rpv_bench
