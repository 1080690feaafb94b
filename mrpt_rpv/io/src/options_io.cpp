#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/export_options.h>
#include <mrpt_rpv/io/file_checks.h>
#include <mrpt_rpv/io/options_io.h>
#include "text_util.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace mrpt_rpv::io
{
using namespace detail;


std::vector<std::pair<std::string, std::string>> optionValues(const Options& o) { return o.values(); }

std::string optionsSummary(const Options& o)
{
	std::string s;
	for (const auto& [k, v] : optionValues(o)) s += (s.empty() ? "" : " ") + k + "=" + v;
	return s;
}

std::string optionsIni(const Options& o)
{
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, kOptionsSection);
	return ini.getContent();
}

namespace
{
/** One logical line of an INI file: continuation lines joined. */
struct IniLine
{
	std::string text;
	size_t number = 0;
};

std::vector<IniLine> iniLines(const std::string& text)
{
	std::vector<IniLine> out;
	std::istringstream in(text);
	bool joining = false;
	size_t n = 0;
	for (std::string l; std::getline(in, l);)
	{
		n++;
		if (!l.empty() && l.back() == '\r') l.pop_back();
		const bool continues = !l.empty() && l.back() == '\\';
		if (continues) l.pop_back();
		if (joining) out.back().text += l;
		else out.push_back({l, n});
		joining = continues;
	}
	return out;
}

/** Section name of a "[name]" line, as written; false if not one. */
bool sectionOf(const std::string& t, std::string& section)
{
	if (t.empty() || t[0] != '[') return false;
	const auto close = t.find(']');
	section = trim(t.substr(1, close == std::string::npos ? std::string::npos : close - 1));
	return true;
}

/** Key of a "key = value" line, lower case ("" if none). */
std::string keyOf(const std::string& t)
{
	if (t.empty() || t[0] == ';' || t[0] == '#' || t[0] == '@') return "";
	const auto eq = t.find('=');
	return eq == std::string::npos ? "" : lower(trim(t.substr(0, eq)));
}

bool wanted(const std::vector<std::string>& sections, const std::string& s)
{
	if (sections.empty()) return true;
	return std::any_of(sections.begin(), sections.end(), [&](const std::string& w) { return lower(w) == s; });
}

[[noreturn]] void twice(const std::string& path, const std::string& section, const IniLine& first, const IniLine& again)
{
	const std::string t = trim(again.text);
	const std::string key = trim(t.substr(0, t.find('=')));
	throw InputError(path, "[" + section + "] key '" + key + "' is given twice (lines " + std::to_string(first.number) +
							   " and " + std::to_string(again.number) + "; MRPT would use the last silently)");
}

}  // namespace

void checkDuplicateIniKeys(const std::string& path, const std::string& text, const std::vector<std::string>& sections)
{
	std::map<std::pair<std::string, std::string>, IniLine> seen;
	std::string section;
	for (const IniLine& l : iniLines(text))
	{
		const std::string t = trim(l.text);
		if (sectionOf(t, section) || !wanted(sections, lower(section))) continue;
		const std::string key = keyOf(t);
		if (key.empty()) continue;
		const auto [it, added] = seen.emplace(std::make_pair(lower(section), key), l);
		if (!added) twice(path, section, it->second, l);
	}
}

std::string readConfigFile(const std::string& path, const std::vector<std::string>& sections)
{
	std::string text = readRegularFile(path, kMaxConfigBytes, "config file");
	if (!sections.empty()) checkDuplicateIniKeys(path, text, sections);
	return text;
}

namespace
{
/** Section `section` of the INI file `path` into `o`; false if the file has
 * no such section (o keeps its values). */
bool loadSection(const std::string& path, const std::string& section, mrpt::config::CLoadableOptions& o)
{
	const std::string text = readConfigFile(path, {section});
	try
	{
		mrpt::config::CConfigFileMemory ini(text);
		const bool exists = ini.sectionExists(section);
		o.loadFromConfigFile(ini, section);
		return exists;
	}
	catch (const std::invalid_argument& e)
	{
		throw InputError(path, "[" + section + "] " + e.what());
	}
	catch (const std::exception& e)
	{
		// MRPT's own syntax errors, e.g. an unclosed "$env{" or "$eval{",
		// are std::runtime_errors (thrown while parsing the text or reading
		// a key).
		throw InputError(path, "[" + section + "] " + exceptionReason(e));
	}
}
}  // namespace

void loadOptionsFile(const std::string& path, Options& o, std::vector<std::string>* warnings)
{
	if (!loadSection(path, kOptionsSection, o) && warnings)
		warnings->push_back(path + ": no [" + std::string(kOptionsSection) + "] section, using the defaults");
}

void loadStructureOptionsFile(const std::string& path, StructureOptions& o)
{
	loadSection(path, kStructureSection, o);
}

std::string structureOptionsIni(const StructureOptions& o)
{
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, kStructureSection);
	return ini.getContent();
}

void loadExportOptionsFile(const std::string& path, ExportOptions& o)
{
	loadSection(path, kExportSection, o);
	try
	{
		o.validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw InputError(path, "[" + std::string(kExportSection) + "] " + e.what());
	}
}

std::string exportOptionsIni(const ExportOptions& o)
{
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, kExportSection);
	return ini.getContent();
}

void setOption(Options& o, const std::string& key, const std::string& value)
{
	if (value.find_first_of(";#\r\n") != std::string::npos || value.find("//") != std::string::npos)
		throw std::invalid_argument(key + ": '" + value + "' is not a valid value");
	mrpt::config::CConfigFileMemory ini;
	ini.write(kOptionsSection, key, value);
	o.loadFromConfigFile(ini, kOptionsSection);
}

}  // namespace mrpt_rpv::io
