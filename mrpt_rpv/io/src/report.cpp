// The JSON report of a run.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>
#include "structure_out.h"

#include <charconv>
#include <cmath>

namespace mrpt_rpv::io
{
using nlohmann::json;

namespace
{
json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// An option value as JSON: a number when it is one, else the text.
json optionValue(const std::string& v)
{
	double d = 0;
	const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
	if (v.empty() || ec != std::errc() || ptr != v.data() + v.size()) return v;
	int64_t i = 0;
	const auto [iptr, iec] = std::from_chars(v.data(), v.data() + v.size(), i);
	if (iec == std::errc() && iptr == v.data() + v.size()) return i;
	uint64_t u = 0;
	const auto [uptr, uec] = std::from_chars(v.data(), v.data() + v.size(), u);
	if (uec == std::errc() && uptr == v.data() + v.size()) return u;
	return d;
}

/** (key, value) pairs of an options object as a JSON object. */
json optionsJson(const std::vector<std::pair<std::string, std::string>>& values)
{
	json o = json::object();
	for (const auto& [k, v] : values) o[k] = optionValue(v);
	return o;
}

json inputJson(const ExportData& d)
{
	json j;
	if (d.map)
	{
		j["path"] = d.map->path;
		j["format"] = toString(d.map->format);
		if (!d.map->image_path.empty()) j["image"] = d.map->image_path;
		if (d.map->has_origin) j["requested_origin"] = {d.map->origin.x, d.map->origin.y, d.map->origin.phi};
		if (d.map->format == MapFormat::RosYaml || d.map->format == MapFormat::Image)
			j["pixels"] = {{"negate", d.map->image.negate}, {"occupied_thresh", d.map->image.occupied_thresh},
				{"free_thresh", d.map->image.free_thresh}, {"mode", toString(d.map->image.mode)},
				{"scale_semantics", toString(d.map->image.scale)}};
		j["warnings"] = d.map->warnings;
	}
	if (d.grid)
		j["grid"] = {{"width", d.grid->getSizeX()}, {"height", d.grid->getSizeY()},
			{"resolution", d.grid->getResolution()}, {"x_min", d.grid->getXMin()}, {"x_max", d.grid->getXMax()},
			{"y_min", d.grid->getYMin()}, {"y_max", d.grid->getYMax()}};
	return j;
}

json qualityJson(const Quality& q)
{
	return {{"recall", q.recall}, {"precision", q.precision}, {"f1", q.f1}, {"free_violation", q.free_violation},
		{"paper_D", q.paper_D}, {"paper_fitness", q.paper_fitness}, {"n_segments", q.n_segments},
		{"compression", finiteOrNull(q.compression)}, {"total_length_m", q.total_length_m},
		{"n_occupied", q.n_occupied}, {"n_samples", q.n_samples}};
}

json runJson(const Result& r)
{
	json trace = json::array();
	for (const auto& t : r.trace)
		trace.push_back({{"generation", t.generation}, {"elapsed_s", t.elapsed_s},
			{"best_fitness", finiteOrNull(t.best_fitness)}, {"mean_fitness", finiteOrNull(t.mean_fitness)}});
	return {{"generations", r.generations}, {"evaluations", r.evaluations}, {"elapsed_s", r.elapsed_s},
		{"best_fitness", finiteOrNull(r.best_fitness)}, {"stop_reason", toString(r.stop_reason)},
		{"n_segments", r.segments.size()}, {"summary", r.summary()}, {"trace", trace}};
}
}  // namespace

void writeReport(const std::string& path, const ExportData& d)
{
	json j;
	j["tool"] = d.tool;
	j["input"] = inputJson(d);
	j["frame"] = {{"name", toString(d.frame.frame)}, {"description", d.frame.description},
		{"pose_from_grid", {d.frame.pose.x, d.frame.pose.y, d.frame.pose.phi}}};
	if (d.options) j["options"] = optionsJson(optionValues(*d.options));
	j["quality"] = qualityJson(d.quality);
	if (d.result) j["run"] = runJson(*d.result);
	if (d.structure) j["structure"] = detail::structureReport(d);
	if (d.structure_options) j["structure_options"] = optionsJson(d.structure_options->values());
	if (d.export_options) j["export_options"] = optionsJson(d.export_options->values());
	j["outputs"] = d.outputs;
	writeTextAtomically(path, [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

}  // namespace mrpt_rpv::io
