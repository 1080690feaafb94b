// Output formats by extension, and the CSV / GeoJSON writers of ExportData.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include "structure_out.h"
#include "text_util.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace mrpt_rpv::io
{
using namespace detail;

namespace
{
std::string supportedList()
{
	std::string s;
	for (OutputFormat f : allOutputFormats()) s += (s.empty() ? "" : ", ") + extensionOf(f);
	return s + ", .world";
}

// The metadata both vector formats carry.
SegmentFile segmentFileOf(const ExportData& d)
{
	SegmentFile f;
	f.segments = d.frame.apply(d.segments);
	if (d.map) f.meta["source"] = d.map->path;
	if (d.map) f.meta["format"] = toString(d.map->format);
	f.meta["frame"] = d.frame.description;
	f.meta["units"] = "metres";
	if (!d.tool.empty()) f.meta["tool"] = d.tool;
	if (d.options) f.meta["options"] = optionsSummary(*d.options);
	if (d.result) f.meta["result"] = d.result->summary();
	return f;
}
}  // namespace

const std::vector<OutputFormat>& allOutputFormats()
{
	static const std::vector<OutputFormat> all = {OutputFormat::Csv, OutputFormat::GeoJson, OutputFormat::Svg,
		OutputFormat::Png, OutputFormat::Dxf, OutputFormat::Scene, OutputFormat::Report, OutputFormat::SdfWorld,
		OutputFormat::RmfBuilding, OutputFormat::Nav2Zones, OutputFormat::RouteGraph, OutputFormat::SegmentMap};
	return all;
}

bool needsStructure(OutputFormat f) { return f == OutputFormat::RouteGraph; }

std::string extensionOf(OutputFormat f)
{
	switch (f)
	{
		case OutputFormat::Csv: return ".csv";
		case OutputFormat::GeoJson: return ".geojson";
		case OutputFormat::Svg: return ".svg";
		case OutputFormat::Png: return ".png";
		case OutputFormat::Dxf: return ".dxf";
		case OutputFormat::Scene: return ".3Dscene";
		case OutputFormat::Report: return ".json";
		case OutputFormat::SdfWorld: return ".sdf";
		case OutputFormat::RmfBuilding: return ".building.yaml";
		case OutputFormat::Nav2Zones: return ".nav2.yaml";
		case OutputFormat::RouteGraph: return ".route.geojson";
		case OutputFormat::SegmentMap: return ".segmentmap.gz";
	}
	return "?";
}

OutputFormat outputFormatOf(const std::string& path)
{
	// The longest extension first: a.route.geojson is a route graph.
	std::vector<std::pair<std::string, OutputFormat>> exts = {{".world", OutputFormat::SdfWorld}};
	for (OutputFormat f : allOutputFormats()) exts.emplace_back(extensionOf(f), f);
	std::stable_sort(exts.begin(), exts.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
	for (const auto& [ext, f] : exts)
		if (endsWithNoCase(path, ext) && path.size() > ext.size()) return f;
	throw InputError(path, "unknown output extension (supported: " + supportedList() + ")");
}

void writeOutput(const std::string& path, const ExportData& data)
{
	switch (outputFormatOf(path))
	{
		case OutputFormat::Csv: return writeCsv(path, data);
		case OutputFormat::GeoJson: return writeGeoJson(path, data);
		case OutputFormat::Svg: return writeSvgOverlay(path, data);
		case OutputFormat::Png: return writePngOverlay(path, data);
		case OutputFormat::Dxf: return writeDxf(path, data);
		case OutputFormat::Scene: return writeScene(path, data);
		case OutputFormat::Report: return writeReport(path, data);
		case OutputFormat::SdfWorld: return writeSdfWorld(path, data);
		case OutputFormat::RmfBuilding: return writeRmfBuilding(path, data);
		case OutputFormat::Nav2Zones: return writeNav2Zones(path, data);
		case OutputFormat::RouteGraph: return writeRouteGraph(path, data);
		case OutputFormat::SegmentMap: return writeSegmentMap(path, data);
	}
}

void checkPlotPath(const std::string& path)
{
	if (!endsWithNoCase(path, ".svg") && !endsWithNoCase(path, ".png"))
		throw InputError(path, "unknown plot extension (supported: .svg, .png)");
}

void writeCsv(const std::string& path, const ExportData& data)
{
	writeSegmentsCsv(path, segmentFileOf(data));
}

void writeGeoJson(const std::string& path, const ExportData& data)
{
	if (!data.structure) return writeSegmentsGeoJson(path, segmentFileOf(data));
	const nlohmann::json j = structureGeoJson(data, segmentFileOf(data).meta);
	writeTextAtomically(path, [&](std::ostream& o) { o << j.dump(1) << "\n"; });
}

}  // namespace mrpt_rpv::io
