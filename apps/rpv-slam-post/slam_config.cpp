// rpv-slam-post's INI files, checked before MRPT reads them (MRPT's readers
// take "abc" as 0, -1 as 65535 and the last of two equal keys).
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "files.h"
#include "slam_post.h"

namespace rpv_slam_post
{
using mrpt_rpv::io::InputError;

namespace
{
enum class Kind
{
	Bool,
	Number,
	Integer,
};

/** A key and its values: [lo, hi] for numbers. */
struct KeyRule
{
	std::string key;
	Kind kind;
	double lo = 0, hi = 0;
};

/** The keys of TInsertionOptions::loadFromConfigFile (MRPT 2.5.8) and their
 * ranges (MRPT indexes tables by the certainties, loops by the decimation). */
const std::vector<KeyRule>& insertionRules()
{
	static const std::vector<KeyRule> k = {{"mapAltitude", Kind::Number, -1e4, 1e4}, {"useMapAltitude", Kind::Bool},
		{"maxDistanceInsertion", Kind::Number, 1e-3, 1e4}, {"maxOccupancyUpdateCertainty", Kind::Number, 0, 0.999},
		{"maxFreenessUpdateCertainty", Kind::Number, 0, 0.999}, {"maxFreenessInvalidRanges", Kind::Number, 0, 0.999},
		{"considerInvalidRangesAsFreeSpace", Kind::Bool}, {"decimation", Kind::Integer, 1, 10000},
		{"horizontalTolerance", Kind::Number, 0, M_PI}, {"CFD_features_gaussian_size", Kind::Number, 0, 1000},
		{"CFD_features_median_size", Kind::Number, 0, 1000}, {"wideningBeamsWithDistance", Kind::Bool}};
	return k;
}

const std::vector<KeyRule>& gridRules()
{
	static const std::vector<KeyRule> k = {{"resolution", Kind::Number, 1e-12, 10}};
	return k;
}

/** MRPT's enums in [ICP] and [MappingApplication]: a name or a number. */
bool isNameKey(const std::string& key)
{
	for (const char* k : {"ICP_algorithm", "ICP_covariance_method", "likelihoodMapSelection"})
		if (key == k) return true;
	return false;
}

std::string clean(std::string v)
{
	for (const char* c : {";", "//", "#"})
		if (const auto pos = v.find(c); pos != std::string::npos) v.erase(pos);
	const auto b = v.find_first_not_of(" \t\r\n"), e = v.find_last_not_of(" \t\r\n");
	return b == std::string::npos ? std::string() : v.substr(b, e - b + 1);
}

bool isNumber(const std::string& v, double& out)
{
	char* end = nullptr;
	out = std::strtod(v.c_str(), &end);
	return !v.empty() && end == v.c_str() + v.size() && std::isfinite(out);
}

bool isBool(const std::string& v)
{
	for (const char* b : {"true", "false", "yes", "no", "on", "off", "1", "0", "True", "False", "TRUE", "FALSE"})
		if (v == b) return true;
	return false;
}

bool isName(const std::string& v)
{
	return !v.empty() && std::all_of(v.begin(), v.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

std::string range(const KeyRule& r)
{
	char buf[96];
	std::snprintf(buf, sizeof(buf), r.kind == Kind::Integer ? "an integer in [%.0f, %.0f]" : "a number in [%g, %g]", r.lo, r.hi);
	return buf;
}

/** What is wrong with `v` as a value of `r`, or "". */
std::string problemOf(const KeyRule& r, const std::string& v)
{
	double d = 0;
	if (r.kind == Kind::Bool) return isBool(v) ? "" : "is not true or false";
	if (!isNumber(v, d)) return "is not a finite number";
	if (d < r.lo || d > r.hi || (r.kind == Kind::Integer && d != std::floor(d))) return "must be " + range(r);
	return "";
}

/** Every key of `section` against `rules` (unknown keys are errors). */
void checkSection(const mrpt::config::CConfigFileBase& ini, const std::string& path, const std::string& section,
	const std::vector<KeyRule>& rules)
{
	std::vector<std::string> present;
	ini.getAllKeys(section, present);
	for (const auto& raw : present)
	{
		const std::string k = clean(raw), v = clean(ini.read_string(section, raw, ""));
		const auto it = std::find_if(rules.begin(), rules.end(), [&](const KeyRule& r) { return r.key == k; });
		if (it == rules.end()) throw InputError(path, k + ": unknown key in section [" + section + "]");
		if (const std::string p = problemOf(*it, v); !p.empty())
			throw InputError(path, "[" + section + "] " + k + ": '" + v + "' " + p);
	}
}

bool icpValueOk(const std::string& key, const std::string& v)
{
	double d = 0;
	return isNumber(v, d) || isBool(v) || (isNameKey(key) && isName(v));
}

/** Every value of an icp-slam section: a number, true/false, or a name for
 * MRPT's enums (unknown keys are MRPT's business). */
void checkIcpSection(const mrpt::config::CConfigFileBase& ini, const std::string& path, const std::string& section)
{
	std::vector<std::string> present;
	ini.getAllKeys(section, present);
	for (const auto& raw : present)
	{
		const std::string k = clean(raw), v = clean(ini.read_string(section, raw, ""));
		if (!icpValueOk(k, v))
			throw InputError(path, "[" + section + "] " + k + ": '" + v + "' is not a number, true or false" +
									   (isNameKey(k) ? " or a name" : ""));
	}
}
}  // namespace

const std::vector<std::string>& insertionKeys()
{
	static const std::vector<std::string> k = [] {
		std::vector<std::string> out;
		for (const auto& r : insertionRules()) out.push_back(r.key);
		return out;
	}();
	return k;
}

void loadConfig(const std::string& path, Config& c)
{
	const std::string text = rpv_apps::checkedIniFile(path, {"GRID", "GRID_INSERTION"});  // [RPV]: loadOptionsFile()
	std::vector<std::string> warnings;
	mrpt_rpv::io::loadOptionsFile(path, c.rpv, &warnings);
	mrpt_rpv::io::loadStructureOptionsFile(path, c.structure_options);
	mrpt_rpv::io::loadExportOptionsFile(path, c.export_options);
	mrpt::config::CConfigFileMemory ini(text);
	checkSection(ini, path, "GRID", gridRules());
	checkSection(ini, path, "GRID_INSERTION", insertionRules());
	if (ini.keyExists("GRID", "resolution"))
		c.resolution = ini.read_double("GRID", "resolution", c.resolution), c.resolution_source = path + " [GRID] resolution";
	c.insertion.loadFromConfigFile(ini, "GRID_INSERTION");
}

void loadIcpConfig(const std::string& path, Config& c)
{
	const std::string text = rpv_apps::checkedIniFile(path, {"ICP", "MappingApplication*"});
	const auto sections = rpv_apps::iniSections(text);
	if (std::find(sections.begin(), sections.end(), "MappingApplication") == sections.end())
		throw InputError(path, "section [MappingApplication] is missing (MRPT's icp-slam configuration: "
							   "[MappingApplication] with the map builder's keys, and [ICP])");
	const mrpt::config::CConfigFileMemory ini(text);
	for (const char* s : {"ICP", "MappingApplication"}) checkIcpSection(ini, path, s);
	c.icp_config = path;
	c.icp_text = text;
}

}  // namespace rpv_slam_post
