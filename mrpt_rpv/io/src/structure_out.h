// The structure stage in the outputs: GeoJSON features, the report's
// "structure" member, the SVG and PNG layers (private to mrpt_rpv_io).
#pragma once

#include <mrpt_rpv/io/outputs.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <map>
#include <ostream>
#include <string>

namespace mrpt_rpv::io::detail
{
/** The FeatureCollection of data.structure (walls, doors, rooms, free
 * space; output frame), with `meta` as its member "rpv". */
nlohmann::json structureGeoJson(const ExportData& data, const std::map<std::string, std::string>& meta);

/** The report's "structure" member: counts, timing, warnings, the graph's
 * quality, vertices, walls, chains, doors and rooms (output frame). */
nlohmann::json structureReport(const ExportData& data);

/** SVG groups: filled rooms with their numbers, then the wall graph and the
 * doors (output frame, metres; inside the y-flipping group). */
void svgStructure(std::ostream& o, const ExportData& data);

/** The rooms tinted and the doors drawn into `img`, a picture of the grid
 * scaled by k (BGR, north up). */
void pngStructure(cv::Mat& img, const ExportData& data, int k);

// --- shared with picture.cpp (defined there) -----------------------------
/** A bounding box in the output frame. */
struct OutputBox
{
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	void add(const mrpt::math::TPoint2D& p);
};
/** The box of data.grid's corners (needs a grid) and of `segs` (output frame). */
OutputBox outputBox(const ExportData& d, const std::vector<mrpt::math::TSegment2D>& segs);

/** A coordinate in the SVG outputs: 12 significant digits of roundNano(v). */
std::string svgNumber(double v);
/** `<g id=ID stroke=COLOUR stroke-width=WIDTH ...>` with one `<line>` per segment. */
void svgLineGroup(std::ostream& o, const char* id, const char* colour, double width,
				  const std::vector<mrpt::math::TSegment2D>& segs);
/** Grid metres -> overlay pixel of a picture scaled by k (sub-pixel, 4
 * fractional bits, for cv::line's shift 4). */
cv::Point overlayPixel(const mrpt::maps::COccupancyGridMap2D& g, const mrpt::math::TPoint2D& p, double k);

// --- shared by the writers of other tools' files (defined in structure_out.cpp)
/** The shortest text that reads back as roundNano(v) ("0" for -0). */
std::string plainNumber(double v);
/** A name for a world, model or building: the map file's name without its
 * extensions, every character but letters, digits, '_' and '-' as '_';
 * `fallback` without a map or for an empty stem. */
std::string mapStemName(const ExportData& d, const std::string& fallback);
/** The door segments of s (graph vertices), in Structure::doors order. */
std::vector<mrpt::math::TSegment2D> doorSegments(const Structure& s);
/** Where a door's two jambs meet: its middle. */
mrpt::math::TPoint2D doorMiddle(const Structure& s, const Door& d);

/** [x, y] of a GeoJSON coordinate (roundNano()). */
nlohmann::json xy(const mrpt::math::TPoint2D& p);
/** The vertices of a wall chain of d.structure, in the output frame. */
std::vector<mrpt::math::TPoint2D> chainPoints(const ExportData& d, const std::vector<size_t>& chain);

/** A ring in the output frame, orientation kept (the frame is rigid). */
std::vector<mrpt::math::TPoint2D> ringOut(const ExportData& d, const std::vector<mrpt::math::TPoint2D>& ring);

}  // namespace mrpt_rpv::io::detail
