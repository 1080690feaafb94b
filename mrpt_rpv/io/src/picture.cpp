// The grid with the segments over it: SVG (metres, y up) and PNG (north up).
#include <mrpt/img/CImage.h>
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include "png_util.h"
#include "structure_out.h"
#include "text_util.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace mrpt_rpv::io
{
using namespace detail;

namespace
{
const cv::Scalar kSegmentBgr(40, 40, 230);	// red
const cv::Scalar kEndpointBgr(200, 90, 0);	// blue
const char* kSegmentSvg = "#e62828";

void requireGrid(const std::string& path, const ExportData& d)
{
	if (!d.grid) throw OutputError(path, "no grid map to draw");
}

/** The grid as an 8-bit grey picture, 255 * p_free (white free, black
 * occupied, mid-grey unknown), row 0 = max y (north up). */
cv::Mat gridPicture(const mrpt::maps::COccupancyGridMap2D& g)
{
	const int W = int(g.getSizeX()), H = int(g.getSizeY());
	cv::Mat img(H, W, CV_8UC1);
	for (int cy = 0; cy < H; cy++)
	{
		uint8_t* row = img.ptr<uint8_t>(H - 1 - cy);
		for (int cx = 0; cx < W; cx++) row[cx] = uint8_t(std::lround(255.0 * g.getCell(cx, cy)));
	}
	return img;
}

std::string base64(const std::vector<uchar>& bytes)
{
	static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
	std::string out;
	out.reserve((bytes.size() + 2) / 3 * 4);
	for (size_t i = 0; i < bytes.size(); i += 3)
	{
		const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
						   (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
		out += t[(n >> 18) & 63];
		out += t[(n >> 12) & 63];
		out += i + 1 < bytes.size() ? t[(n >> 6) & 63] : '=';
		out += i + 2 < bytes.size() ? t[n & 63] : '=';
	}
	return out;
}

std::string pngDataUri(const cv::Mat& img)
{
	std::vector<uchar> png;
	if (!cv::imencode(".png", img, png)) throw std::runtime_error("PNG encoding failed");
	return "data:image/png;base64," + base64(png);
}


void svgImage(std::ostream& o, const ExportData& d)
{
	const auto& g = *d.grid;
	const double c = std::cos(d.frame.pose.phi), s = std::sin(d.frame.pose.phi);
	const auto e = d.frame.apply({g.getXMin(), g.getYMax()});
	// Image (u right, v down, metres) -> output frame: R diag(1,-1) (u,v) + e.
	o << "  <image id=\"grid\" x=\"0\" y=\"0\" width=\"" << svgNumber(g.getXMax() - g.getXMin()) << "\" height=\""
	  << svgNumber(g.getYMax() - g.getYMin()) << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\""
	  << " transform=\"matrix(" << svgNumber(c) << ' ' << svgNumber(s) << ' ' << svgNumber(s) << ' ' << svgNumber(-c) << ' ' << svgNumber(e.x)
	  << ' ' << svgNumber(e.y) << ")\"\n    xlink:href=\"" << pngDataUri(gridPicture(g)) << "\"/>\n";
}


/** "12 segments", or "40 walls, 6 doors, 7 rooms". */
std::string contentsOf(const ExportData& d)
{
	if (!d.structure) return std::to_string(d.segments.size()) + " segments";
	const Structure& s = *d.structure;
	return std::to_string(s.graph.walls.size()) + " walls, " + std::to_string(s.doors.size()) + " doors, " +
		   std::to_string(s.rooms.size()) + " rooms";
}

void svgDocument(std::ostream& o, const ExportData& d)
{
	const auto segs = d.frame.apply(d.segments);
	const double res = d.grid->getResolution();
	OutputBox b = outputBox(d, segs);
	const double margin = 2 * res, w = b.x1 - b.x0 + 2 * margin, h = b.y1 - b.y0 + 2 * margin;
	const double px_per_m = std::clamp(1000.0 / std::max(w, h), 1.0 / res, 8.0 / res);
	o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	  << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\"\n"
	  << "  width=\"" << std::lround(w * px_per_m) << "\" height=\"" << std::lround(h * px_per_m) << "\" viewBox=\""
	  << svgNumber(b.x0 - margin) << ' ' << svgNumber(-(b.y1 + margin)) << ' ' << svgNumber(w) << ' ' << svgNumber(h) << "\">\n";
	o << " <title>" << xmlEscape(d.map ? d.map->path : std::string("grid map")) << ": " << contentsOf(d) << "</title>\n";
	o << " <desc>User units are metres; frame " << xmlEscape(d.frame.description)
	  << ". SVG y points down: the group below flips it, so coordinates are the map's (x, y).</desc>\n";
	o << " <g transform=\"scale(1,-1)\">\n";
	svgImage(o, d);
	if (d.structure) detail::svgStructure(o, d);
	else svgLineGroup(o, "segments", kSegmentSvg, 1.5 * res, segs);
	o << " </g>\n</svg>\n";
}

}  // namespace

namespace detail
{
void OutputBox::add(const mrpt::math::TPoint2D& p)
{
	x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
}

OutputBox outputBox(const ExportData& d, const std::vector<mrpt::math::TSegment2D>& segs)
{
	const auto& g = *d.grid;
	OutputBox b;
	for (double x : {double(g.getXMin()), double(g.getXMax())})
		for (double y : {double(g.getYMin()), double(g.getYMax())}) b.add(d.frame.apply({x, y}));
	for (const auto& s : segs) b.add(s.point1), b.add(s.point2);
	return b;
}

std::string svgNumber(double v)
{
	std::ostringstream s;
	s << std::setprecision(12) << roundNano(v);
	return s.str();
}

void svgLineGroup(std::ostream& o, const char* id, const char* colour, double width,
				  const std::vector<mrpt::math::TSegment2D>& segs)
{
	o << "  <g id=\"" << id << "\" stroke=\"" << colour << "\" stroke-width=\"" << svgNumber(width)
	  << "\" stroke-linecap=\"round\" fill=\"none\">\n";
	for (const auto& s : segs)
		o << "   <line x1=\"" << svgNumber(s.point1.x) << "\" y1=\"" << svgNumber(s.point1.y) << "\" x2=\"" << svgNumber(s.point2.x)
		  << "\" y2=\"" << svgNumber(s.point2.y) << "\"/>\n";
	o << "  </g>\n";
}

cv::Point overlayPixel(const mrpt::maps::COccupancyGridMap2D& g, const mrpt::math::TPoint2D& p, double k)
{
	const double res = g.getResolution();
	const double u = (p.x - g.getXMin()) / res * k, v = (g.getYMax() - p.y) / res * k;
	return {int(std::lround(u * 16)), int(std::lround(v * 16))};
}
}  // namespace detail

void writeSvgOverlay(const std::string& path, const ExportData& data)
{
	requireGrid(path, data);
	writeTextAtomically(path, [&](std::ostream& o) { svgDocument(o, data); });
}

void writePngOverlay(const std::string& path, const ExportData& data)
{
	requireGrid(path, data);
	const auto& g = *data.grid;
	const int W = int(g.getSizeX()), H = int(g.getSizeY());
	const int k = std::clamp(int(std::ceil(800.0 / std::max(W, H))), 1, 8);
	cv::Mat grey = gridPicture(g), img;
	cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
	if (k > 1) cv::resize(img, img, cv::Size(W * k, H * k), 0, 0, cv::INTER_NEAREST);
	const int thick = std::max(2, k / 2 + 1);
	if (data.structure) detail::pngStructure(img, data, k);
	for (const auto& s : data.structure ? data.structure->graph.segments() : data.segments)
	{
		const cv::Point a = overlayPixel(g, s.point1, k), b = overlayPixel(g, s.point2, k);
		cv::line(img, a, b, kSegmentBgr, thick, cv::LINE_AA, 4);
		for (const cv::Point& e : {a, b}) cv::circle(img, e, thick * 16, kEndpointBgr, -1, cv::LINE_AA, 4);
	}
	writeBytesAtomically(path, encodePng(path, img));
}

void writeImageAtomically(const std::string& path, const mrpt::img::CImage& img)
{
	cv::Mat m;
	img.asCvMat(m, mrpt::img::SHALLOW_COPY);
	const auto dot = path.find_last_of('.');
	writeBytesAtomically(path, encodeImage(path, m, dot == std::string::npos ? ".png" : lower(path.substr(dot))));
}

}  // namespace mrpt_rpv::io
