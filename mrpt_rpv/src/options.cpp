#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_rpv/options.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace mrpt_rpv
{
std::string toString(Mode m)
{
	switch (m)
	{
		case Mode::Paper: return "paper";
		case Mode::Weighted: return "weighted";
	}
	return "?";
}

Mode modeFromString(const std::string& s)
{
	if (s == "paper") return Mode::Paper;
	if (s == "weighted") return Mode::Weighted;
	throw std::invalid_argument(
		"mode: '" + s + "' is not one of: paper, weighted");
}

namespace
{
[[noreturn]] void badValue(const std::string& key, const std::string& v, const char* what)
{
	throw std::invalid_argument(
		key + ": '" + v + "' is not " + what);
}

// Strips a trailing INI comment ("; ...", "// ...", "# ...") and blanks.
std::string cleanValue(std::string v)
{
	for (const char* c : {";", "//", "#"})
	{
		const auto pos = v.find(c);
		if (pos != std::string::npos) v.erase(pos);
	}
	const auto b = v.find_first_not_of(" \t\r\n");
	const auto e = v.find_last_not_of(" \t\r\n");
	return b == std::string::npos ? std::string() : v.substr(b, e - b + 1);
}

template <typename T>
T parseInteger(const std::string& key, const std::string& v)
{
	T out{};
	const char* end = v.data() + v.size();
	const auto [ptr, ec] = std::from_chars(v.data(), end, out);
	if (ec != std::errc() || ptr != end || v.empty())
		badValue(key, v, "an integer in range");
	return out;
}

double parseDouble(const std::string& key, const std::string& v)
{
	double out = 0;
	const char* end = v.data() + v.size();
	const auto [ptr, ec] = std::from_chars(v.data(), end, out);
	if (ec != std::errc() || ptr != end || v.empty() || !std::isfinite(out))
		badValue(key, v, "a finite number");
	return out;
}

template <typename T>
void parseInto(T& field, const std::string& key, const std::string& v)
{
	if constexpr (std::is_same_v<T, double>)
		field = parseDouble(key, v);
	else if constexpr (std::is_same_v<T, Mode>)
		field = modeFromString(v);
	else
		field = parseInteger<T>(key, v);
}

template <typename T>
std::string format(const T& v)
{
	if constexpr (std::is_same_v<T, Mode>)
		return toString(v);
	else
	{
		char buf[64];
		const auto r = std::to_chars(buf, buf + sizeof(buf), v);
		return std::string(buf, r.ptr);
	}
}

struct KeyDef
{
	std::string name;
	std::string doc;
	std::function<void(Options&, const std::string&)> set;
	std::function<std::string(const Options&)> get;
};

template <typename T>
KeyDef def(const char* name, T Options::*member, const char* doc)
{
	return {
		name, doc,
		[member, name](Options& o, const std::string& v) {
			parseInto(o.*member, name, v);
		},
		[member](const Options& o) { return format(o.*member); }};
}

const std::vector<KeyDef>& keyDefs()
{
	static const std::vector<KeyDef> defs = {
		def("mode", &Options::mode, "paper | weighted"),
		def("line_penalty", &Options::line_penalty, "fitness cost per line (paper: 5)"),
		def("occupied_threshold", &Options::occupied_threshold, "paper mode: p_occ >= this is occupied"),
		def("line_thickness", &Options::line_thickness, "drawn line width, cells"),
		def("unknown_band", &Options::unknown_band, "weighted: |2p-1| <= this is unknown (weight 0)"),
		def("confident_level", &Options::confident_level, "weighted: |2p-1| >= this weighs 1"),
		def("faint_offset", &Options::faint_offset, "weighted: extra distance of a faint cell, cells"),
		def("unknown_draw_weight", &Options::unknown_draw_weight, "weighted: cost of drawing over unknown, 0..1"),
		def("seed", &Options::seed, "random seed (same seed = same result)"),
		def("population_size", &Options::population_size, "Programs in the population (paper: 50)"),
		def("selection_size", &Options::selection_size, "Programs selected per generation"),
		def("p_add", &Options::p_add, "probability of random line addition"),
		def("p_delete", &Options::p_delete, "probability of random line deletion"),
		def("p_concat", &Options::p_concat, "probability of concatenation"),
		def("p_hill", &Options::p_hill, "probability of hill-climbing"),
		def("hill_k", &Options::hill_k, "hill-climbing tries per child"),
		def("hill_range", &Options::hill_range, "hill-climbing end point move range, cells"),
		def("init_min_lines", &Options::init_min_lines, "initial Programs: min lines"),
		def("init_max_lines", &Options::init_max_lines, "initial Programs: max lines"),
		def("fitness_threshold", &Options::fitness_threshold, "stop when best fitness < this (0: off)"),
		def("max_generations", &Options::max_generations, "stop after this many generations (0: off)"),
		def("max_seconds", &Options::max_seconds, "stop after this many seconds (0: off)"),
		def("stagnation_generations", &Options::stagnation_generations, "stop after this many generations without improvement (0: off)"),
		def("trace_max_points", &Options::trace_max_points, "max points of the fitness trace"),
	};
	return defs;
}

void require(bool ok, const char* key, const std::string& what)
{
	if (!ok) throw std::invalid_argument(std::string(key) + ": " + what);
}
}  // namespace

const std::vector<std::string>& Options::keys()
{
	static const std::vector<std::string> k = [] {
		std::vector<std::string> out;
		for (const auto& d : keyDefs()) out.push_back(d.name);
		return out;
	}();
	return k;
}

void Options::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	std::vector<std::string> present;
	source.getAllKeys(section, present);
	for (const std::string& raw_key : present)
	{
		// Writers may pad key names (saveToConfigFile() does): trim them.
		const std::string k = cleanValue(raw_key);
		const auto& defs = keyDefs();
		const auto it = std::find_if(defs.begin(), defs.end(),
			[&](const KeyDef& d) { return d.name == k; });
		if (it == defs.end())
			throw std::invalid_argument(
				k + ": unknown key in section [" + section + "]");
		it->set(*this, cleanValue(source.read_string(section, raw_key, "")));
	}
}

void Options::saveToConfigFile(
	mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	for (const auto& d : keyDefs())
		target.write(section, d.name, d.get(*this), 24, 12, d.doc);
}

void Options::validate() const
{
	auto finite = [](double v) { return std::isfinite(v); };
	require(finite(line_penalty) && line_penalty >= 0, "line_penalty", "must be >= 0");
	require(occupied_threshold > 0 && occupied_threshold <= 1, "occupied_threshold", "must be in (0, 1]");
	require(line_thickness >= 1 && line_thickness <= 100, "line_thickness", "must be in [1, 100] cells");
	require(unknown_band >= 0 && unknown_band < 1, "unknown_band", "must be in [0, 1)");
	require(confident_level > unknown_band && confident_level <= 1, "confident_level", "must be in (unknown_band, 1]");
	require(finite(faint_offset) && faint_offset >= 0, "faint_offset", "must be >= 0");
	require(unknown_draw_weight >= 0 && unknown_draw_weight <= 1, "unknown_draw_weight", "must be in [0, 1]");
	require(population_size >= 2 && population_size <= 100000, "population_size", "must be in [2, 100000]");
	require(selection_size >= 1 && selection_size <= 100000, "selection_size", "must be in [1, 100000]");
	for (auto [p, k] : {std::pair{p_add, "p_add"}, {p_delete, "p_delete"}, {p_concat, "p_concat"}, {p_hill, "p_hill"}})
		require(p >= 0 && p <= 1, k, "must be a probability in [0, 1]");
	const double sum = p_add + p_delete + p_concat + p_hill;
	require(std::abs(sum - 1.0) <= 1e-6, "p_add", "p_add + p_delete + p_concat + p_hill must be 1 (is " + format(sum) + ")");
	require(hill_k >= 1 && hill_k <= 100000, "hill_k", "must be in [1, 100000]");
	require(finite(hill_range) && hill_range > 0, "hill_range", "must be > 0 cells");
	require(init_min_lines >= 0, "init_min_lines", "must be >= 0");
	require(init_max_lines >= init_min_lines && init_max_lines <= 100000, "init_max_lines", "must be in [init_min_lines, 100000]");
	require(finite(fitness_threshold), "fitness_threshold", "must be finite");
	require(max_generations >= 0, "max_generations", "must be >= 0");
	require(finite(max_seconds) && max_seconds >= 0, "max_seconds", "must be >= 0");
	require(stagnation_generations >= 0, "stagnation_generations", "must be >= 0");
	require(max_generations > 0 || max_seconds > 0 || stagnation_generations > 0 || fitness_threshold > 0,
		"max_generations", "no stop rule: set max_generations, max_seconds, stagnation_generations or fitness_threshold");
	require(trace_max_points >= 2, "trace_max_points", "must be >= 2");
}

}  // namespace mrpt_rpv
