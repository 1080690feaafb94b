// A minimal AutoCAD R12 (AC1009) DXF: header with units and extents, the
// line type and layer tables, one LINE entity per segment, in metres. With
// the structure stage: walls (graph edges) and doors as LINEs on layers
// WALLS and DOORS, every room ring as a closed POLYLINE on ROOMS (R12's
// polyline: LWPOLYLINE came with R14), room numbers as TEXT on ROOM_LABELS.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include "structure_out.h"

#include <algorithm>
#include <charconv>

namespace mrpt_rpv::io
{
namespace
{
const char* kLayer = "WALLS";
const std::pair<const char*, int> kLayers[] = {{"0", 7}, {"WALLS", 1}, {"DOORS", 3}, {"ROOMS", 5}, {"ROOM_LABELS", 8}};

std::string num(double v)
{
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), roundNano(v), std::chars_format::fixed);
	std::string s(buf, r.ptr);
	if (s.find('.') == std::string::npos) s += ".0";
	return s;
}

/** One group: the code right-aligned in 3 columns, then the value. */
void group(std::ostream& o, int code, const std::string& value)
{
	std::string c = std::to_string(code);
	o << std::string(c.size() < 3 ? 3 - c.size() : 0, ' ') << c << "\n" << value << "\n";
}
void group(std::ostream& o, int code, double v) { group(o, code, num(v)); }
void group(std::ostream& o, int code, int v) { group(o, code, std::to_string(v)); }

void point(std::ostream& o, int code, double x, double y)
{
	group(o, code, x);
	group(o, code + 10, y);
	group(o, code + 20, 0.0);
}

void header(std::ostream& o, const std::vector<mrpt::math::TSegment2D>& segs)
{
	// Drawing extents (0,0 without segments), for "zoom to extents".
	double x0 = segs.empty() ? 0 : segs[0].point1.x, x1 = x0;
	double y0 = segs.empty() ? 0 : segs[0].point1.y, y1 = y0;
	for (const auto& s : segs)
		for (const auto& p : {s.point1, s.point2})
			x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
	group(o, 0, "SECTION");
	group(o, 2, "HEADER");
	group(o, 9, "$ACADVER");
	group(o, 1, "AC1009");
	group(o, 9, "$INSUNITS");  // read by LibreCAD/QCAD; 6 = metres
	group(o, 70, 6);
	group(o, 9, "$EXTMIN");
	point(o, 10, x0, y0);
	group(o, 9, "$EXTMAX");
	point(o, 10, x1, y1);
	group(o, 0, "ENDSEC");
}

void tables(std::ostream& o)
{
	group(o, 0, "SECTION");
	group(o, 2, "TABLES");
	group(o, 0, "TABLE");
	group(o, 2, "LTYPE");
	group(o, 70, 1);
	group(o, 0, "LTYPE");
	group(o, 2, "CONTINUOUS");
	group(o, 70, 0);
	group(o, 3, "Solid line");
	group(o, 72, 65);
	group(o, 73, 0);
	group(o, 40, 0.0);
	group(o, 0, "ENDTAB");
	group(o, 0, "TABLE");
	group(o, 2, "LAYER");
	group(o, 70, int(std::size(kLayers)));
	for (const auto& [name, colour] : kLayers)
	{
		group(o, 0, "LAYER");
		group(o, 2, name);
		group(o, 70, 0);
		group(o, 62, colour);
		group(o, 6, "CONTINUOUS");
	}
	group(o, 0, "ENDTAB");
	group(o, 0, "ENDSEC");
}

void lines(std::ostream& o, const char* layer, const std::vector<mrpt::math::TSegment2D>& segs)
{
	for (const auto& s : segs)
	{
		group(o, 0, "LINE");
		group(o, 8, layer);
		point(o, 10, s.point1.x, s.point1.y);
		point(o, 11, s.point2.x, s.point2.y);
	}
}

void closedPolyline(std::ostream& o, const std::vector<mrpt::math::TPoint2D>& ring)
{
	group(o, 0, "POLYLINE");
	group(o, 8, "ROOMS");
	group(o, 66, 1);  // vertices follow
	point(o, 10, 0.0, 0.0);
	group(o, 70, 1);  // closed
	for (const auto& p : ring)
	{
		group(o, 0, "VERTEX");
		group(o, 8, "ROOMS");
		point(o, 10, p.x, p.y);
	}
	group(o, 0, "SEQEND");
	group(o, 8, "ROOMS");
}

void rooms(std::ostream& o, const ExportData& d)
{
	const double height = 8 * (d.grid ? d.grid->getResolution() : 0.05);
	for (const Room& r : d.structure->rooms)
	{
		closedPolyline(o, detail::ringOut(d, r.polygon.outer));
		for (const auto& h : r.polygon.holes) closedPolyline(o, detail::ringOut(d, h));
		const auto p = d.frame.apply(r.label_point);
		group(o, 0, "TEXT");
		group(o, 8, "ROOM_LABELS");
		point(o, 10, p.x, p.y);
		group(o, 40, height);
		group(o, 1, std::to_string(r.id));
	}
}

void entities(std::ostream& o, const ExportData& d, const std::vector<mrpt::math::TSegment2D>& walls)
{
	group(o, 0, "SECTION");
	group(o, 2, "ENTITIES");
	lines(o, kLayer, walls);
	if (d.structure)
	{
		lines(o, "DOORS", d.frame.apply(detail::doorSegments(*d.structure)));
		rooms(o, d);
	}
	group(o, 0, "ENDSEC");
}
}  // namespace

void writeDxf(const std::string& path, const ExportData& data)
{
	const auto segs = data.frame.apply(data.structure ? data.structure->graph.segments() : data.segments);
	writeTextAtomically(path, [&](std::ostream& o) {
		header(o, segs);
		tables(o);
		entities(o, data, segs);
		group(o, 0, "EOF");
	});
}

}  // namespace mrpt_rpv::io
