#include <mrpt/containers/yaml.h>
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/outputs.h>
#include "text_util.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace mrpt_rpv::io
{
using namespace detail;

namespace
{
bool isYamlName(const std::string& f) { return endsWith(lower(f), ".yaml") || endsWith(lower(f), ".yml"); }
bool isGridmapName(const std::string& f)
{
	return endsWith(lower(f), ".gridmap") || endsWith(lower(f), ".gridmap.gz");
}
bool isImageName(const std::string& f)
{
	for (const char* e : {".png", ".pgm", ".bmp", ".jpg", ".jpeg"})
		if (endsWith(lower(f), e)) return true;
	return false;
}

/** Small and shallow enough for MRPT's YAML parser (a recursive descent):
 * a folder may hold any file named .yaml; the loader reports what is wrong
 * with the ones that are not. */
bool yamlLooksParsable(const fs::path& yaml)
{
	std::error_code ec;
	const auto size = fs::file_size(yaml, ec);
	if (ec || size > (1u << 20)) return false;
	std::ifstream in(yaml, std::ios::binary);
	int depth = 0, deepest = 0;
	for (char c; in.get(c);)
	{
		depth += (c == '[' || c == '{') ? 1 : (c == ']' || c == '}') ? -1 : 0;
		deepest = std::max(deepest, depth);
	}
	return deepest <= 32;
}

// The image a YAML names, as a normalized path ("" if unreadable).
std::string imageNamedBy(const fs::path& yaml)
{
	if (!yamlLooksParsable(yaml)) return "";
	try
	{
		const auto y = mrpt::containers::yaml::FromFile(yaml.string());
		if (!y.isMap() || !y.has("image")) return "";
		fs::path img(y["image"].as<std::string>());
		if (img.is_relative()) img = yaml.parent_path() / img;
		return img.lexically_normal().string();
	}
	catch (const std::exception&)
	{
		return "";
	}
}

std::vector<std::string> mapsInFolder(const std::string& dir, bool with_images, std::vector<std::string>* notes)
{
	std::vector<fs::path> files;
	for (const auto& e : fs::directory_iterator(dir))
		if (e.is_regular_file()) files.push_back(e.path());
	std::sort(files.begin(), files.end());
	std::set<std::string> named;
	for (const auto& f : files)
		if (isYamlName(f.string())) named.insert(imageNamedBy(f));
	std::vector<std::string> out;
	for (const auto& f : files)
	{
		const std::string s = f.string();
		if (isYamlName(s) || isGridmapName(s)) out.push_back(s);
		else if (isImageName(s) && !named.count(f.lexically_normal().string()))
		{
			if (with_images) out.push_back(s);
			else if (notes) notes->push_back(s + ": skipped (a plain image needs a resolution)");
		}
	}
	if (out.empty())
		throw InputError(dir, "no map files in this folder (.yaml, .gridmap, .gridmap.gz)");
	return out;
}

/** `pattern` with every "{name}" replaced by `name`, once: what is inserted
 * is not searched again (a map may be named "{name}"). */
std::string substituteName(const std::string& pattern, const std::string& name)
{
	std::string out;
	size_t from = 0;
	for (size_t p; (p = pattern.find("{name}", from)) != std::string::npos; from = p + 6)
		out += pattern.substr(from, p - from) + name;
	return out + pattern.substr(from);
}

ConvertJob jobFor(const std::string& input, const OutputPlan& plan)
{
	const std::string name = mapName(input);
	ConvertJob job;
	job.input = input;
	for (const auto& o : plan.outputs) job.outputs.push_back(substituteName(o, name));
	if (!plan.out_dir.empty())
	{
		const fs::path dir(substituteName(plan.out_dir, name));
		for (const auto& ext : plan.formats) job.outputs.push_back((dir / (name + "." + ext)).string());
	}
	if (!plan.plot.empty())
	{
		fs::path plot(substituteName(plan.plot, name));
		if (!plan.out_dir.empty() && plot.is_relative()) plot = fs::path(substituteName(plan.out_dir, name)) / plot;
		job.plot = plot.string();
	}
	return job;
}

/** A file as sameFile() compares it. */
struct FileKey
{
	std::string resolved;
	bool exists = false;
	dev_t dev = 0;
	ino_t ino = 0;
};

FileKey keyOf(const std::string& path)
{
	FileKey k;
	std::error_code ec;
	fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
	k.resolved = (ec ? fs::path(path).lexically_normal() : p).string();
	struct stat st = {};
	if (::stat(path.c_str(), &st) == 0) k.exists = true, k.dev = st.st_dev, k.ino = st.st_ino;
	return k;
}

std::vector<FileKey> keysOf(const std::vector<std::string>& paths)
{
	std::vector<FileKey> keys;
	for (const auto& p : paths) keys.push_back(keyOf(p));
	return keys;
}

bool same(const FileKey& a, const FileKey& b)
{
	return a.resolved == b.resolved || (a.exists && b.exists && a.dev == b.dev && a.ino == b.ino);
}

/** Length of the valid UTF-8 sequence at s[i], 0 if there is none. */
size_t utf8Length(const std::string& s, size_t i)
{
	const auto u = [&](size_t k) { return i + k < s.size() ? uint8_t(s[i + k]) : 0; };
	const uint8_t c = u(0);
	if (c < 0x80) return 1;
	const size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
	const uint8_t lo = c == 0xe0 ? 0xa0 : c == 0xf0 ? 0x90 : 0x80, hi = c == 0xed ? 0x9f : c == 0xf4 ? 0x8f : 0xbf;
	if (n == 0 || u(1) < lo || u(1) > hi) return 0;
	for (size_t k = 2; k < n; k++)
		if ((u(k) & 0xc0) != 0x80) return 0;
	return n;
}

std::string hexByte(uint8_t c)
{
	char buf[8];
	std::snprintf(buf, sizeof(buf), "\\x%02x", unsigned(c));
	return buf;
}

void checkJobRequest(const ConvertJob& j)
{
	if (j.outputs.empty() && j.plot.empty())
		throw InputError(j.input, "no output requested (use -o FILE or --out-dir DIR)");
	for (const auto& o : j.outputs) outputFormatOf(o);
	if (!j.plot.empty()) checkPlotPath(j.plot);
}

std::vector<std::string> outputsOf(const ConvertJob& j)
{
	std::vector<std::string> all = j.outputs;
	if (!j.plot.empty()) all.push_back(j.plot);
	return all;
}

/** Two jobs writing one file: the hint for several maps. */
void checkAcrossJobs(const std::vector<ConvertJob>& jobs)
{
	std::vector<std::pair<FileKey, size_t>> seen;	// output, job writing it
	for (size_t i = 0; i < jobs.size(); i++)
		for (const auto& o : outputsOf(jobs[i]))
		{
			const FileKey k = keyOf(o);
			for (const auto& [other, job] : seen)
				if (job != i && same(k, other))
					throw InputError(o, "would be written twice (by " + jobs[job].input + " and " + jobs[i].input +
											"); with several maps, use {name} in -o or --out-dir");
			seen.push_back({k, i});
		}
}

void checkJobs(const std::vector<ConvertJob>& jobs, const std::vector<std::string>& other_inputs)
{
	std::vector<std::string> inputs = other_inputs;
	for (const auto& j : jobs) checkJobRequest(j), inputs.push_back(j.input);
	checkAcrossJobs(jobs);
	checkOutputs(allOutputs(jobs), inputs);
}

MapInfo printableInfo(const MapInfo& in)
{
	MapInfo m = in;
	m.path = printablePath(in.path);
	m.image_path = printablePath(in.image_path);
	for (auto& w : m.warnings) w = printablePath(w);
	return m;
}

ExportData exportDataOf(const LoadedMap& map, const MapInfo& info, const ConvertOutcome& out,
	const Options& options, OutputFrame frame, const ConvertJob& job, const std::string& tool)
{
	ExportData d;
	if (out.structure) d.structure = &*out.structure;
	d.grid = &map.grid;
	d.map = &info;
	d.segments = out.result.segments;
	d.frame = frameTransform(map.info, map.grid, frame);
	d.options = &options;
	d.result = &out.result;
	d.quality = out.quality;
	d.tool = tool;
	for (const auto& o : outputsOf(job)) d.outputs.push_back(printablePath(o));
	return d;
}

void writeJob(const ConvertJob& job, const ExportData& d, std::vector<std::string>& written)
{
	for (const auto& o : job.outputs)
	{
		prepareOutputFolder(o);
		writeOutput(o, d);
		written.push_back(o);
	}
	if (job.plot.empty()) return;
	prepareOutputFolder(job.plot);
	writeFitnessPlot(job.plot, d);
	written.push_back(job.plot);
}
}  // namespace

std::vector<std::string> expandInputs(
	const std::vector<std::string>& inputs, bool with_images, std::vector<std::string>* notes)
{
	std::vector<std::string> out;
	for (const auto& in : inputs)
	{
		std::error_code ec;
		if (fs::is_directory(in, ec))
		{
			const auto maps = mapsInFolder(in, with_images, notes);
			out.insert(out.end(), maps.begin(), maps.end());
		}
		else if (fs::exists(in, ec)) out.push_back(in);
		else throw InputError(in, "no such file or folder");
	}
	return out;
}

void checkExtension(const std::string& what, const std::string& ext)
{
	const bool plain = !ext.empty() && ext.front() != '.' && ext.back() != '.' && ext.find("..") == std::string::npos &&
					   std::all_of(ext.begin(), ext.end(), [](unsigned char c) { return std::isalnum(c) || c == '.'; });
	if (!plain)
		throw InputError(what, "'" + ext + "' is not a file extension (letters, digits and inner dots, e.g. csv, building.yaml)");
}

std::vector<ConvertJob> planJobs(const std::vector<std::string>& inputs, const OutputPlan& plan)
{
	if (!plan.out_dir.empty())
		for (const auto& f : plan.formats) checkExtension("--formats", f);
	std::vector<ConvertJob> jobs;
	for (const auto& in : inputs) jobs.push_back(jobFor(in, plan));
	checkJobs(jobs, plan.other_inputs);
	return jobs;
}

bool sameFile(const std::string& a, const std::string& b) { return same(keyOf(a), keyOf(b)); }

void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs)
{
	const auto in = keysOf(inputs), out = keysOf(outputs);
	for (size_t i = 0; i < out.size(); i++)
	{
		for (size_t j = 0; j < in.size(); j++)
			if (same(out[i], in[j]))
				throw InputError(outputs[i], "is the same file as the input " + inputs[j] + ": refusing to overwrite it");
		for (size_t j = 0; j < i; j++)
			if (same(out[i], out[j]))
				throw InputError(outputs[i], "is also written as " + outputs[j] + ": two outputs of one run are the same file");
	}
}

void checkStructureOutputs(const std::vector<std::string>& outputs, bool structure)
{
	for (const auto& o : outputs)
		if (!structure && needsStructure(outputFormatOf(o)))
			throw InputError(o, "a route graph needs the structure stage (rooms and doors): drop --no-structure");
}

std::string printablePath(const std::string& path)
{
	std::string out;
	for (size_t i = 0, n; i < path.size(); i += n)
	{
		n = utf8Length(path, i);
		const uint8_t c = uint8_t(path[i]);
		if (n == 0) n = 1, out += hexByte(c);
		else if (c == '\\') out += "\\\\";
		else if (c < 0x20 || c == 0x7f) out += hexByte(c);
		else out += path.substr(i, n);
	}
	return out;
}

std::vector<std::string> allOutputs(const std::vector<ConvertJob>& jobs)
{
	std::vector<std::string> all;
	for (const auto& j : jobs)
	{
		const auto o = outputsOf(j);
		all.insert(all.end(), o.begin(), o.end());
	}
	return all;
}

Structure buildStructureAfter(const mrpt::maps::COccupancyGridMap2D& grid, const Result& result,
	const Options& options, const StructureOptions& structure, std::chrono::steady_clock::time_point start,
	const ProgressCallback& progress)
{
	const double limit = options.max_seconds > 0 ? options.max_seconds + 1.0 : 0;
	bool late = false;
	auto go_on = [&](double) {
		const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
		late = limit > 0 && t > limit;
		Progress p;
		p.generation = result.generations, p.best_fitness = result.best_fitness, p.elapsed_s = t;
		p.best_lines = result.segments.size(), p.fraction_done = 1.0;
		return !late && (!progress || progress(p));
	};
	Structure s = buildStructure(grid, result.segments, structure, go_on);
	if (late)
		s.stats.warnings.push_back("the structure stage stopped at max_seconds + 1 s: rooms and free space are partial");
	return s;
}

ConvertOutcome convert(const LoadedMap& map, const ConvertJob& job, const Options& options, OutputFrame frame,
	const ProgressCallback& progress, const std::string& tool, const StructureOptions* structure,
	const ExportOptions* exports)
{
	using Clock = std::chrono::steady_clock;
	ConvertOutcome out;
	const auto t0 = Clock::now();
	out.result = vectorize(map.grid, options, progress);
	const auto t1 = Clock::now();
	out.vectorize_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
	if (structure)
	{
		out.structure = buildStructureAfter(map.grid, out.result, options, *structure, t0, progress);
		out.structure_ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
	}
	out.quality = evaluateQuality(map.grid, out.result.segments);
	const MapInfo info = printableInfo(map.info);
	ExportData d = exportDataOf(map, info, out, options, frame, job, tool);
	d.structure_options = structure;
	d.export_options = exports;
	writeJob(job, d, out.written);
	return out;
}

}  // namespace mrpt_rpv::io
