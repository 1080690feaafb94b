// Private: strict INI parsing of the option structs (Options, MatchOptions,
// MergeOptions): an unknown key or an unparsable value is an error.
#pragma once

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mrpt_rpv::detail
{
/** Strips a trailing INI comment ("; ...", "// ...", "# ...") and blanks. */
inline std::string cleanIniValue(std::string v)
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

[[noreturn]] inline void badIniValue(
	const std::string& key, const std::string& v, const char* what)
{
	throw std::invalid_argument(key + ": '" + v + "' is not " + what);
}

inline double parseIniDouble(const std::string& key, const std::string& v)
{
	double out = 0;
	const char* end = v.data() + v.size();
	const auto [ptr, ec] = std::from_chars(v.data(), end, out);
	if (ec != std::errc() || ptr != end || v.empty() || !std::isfinite(out))
		badIniValue(key, v, "a finite number");
	return out;
}

template <typename I>
I parseIniInteger(const std::string& key, const std::string& v)
{
	I out{};
	const char* end = v.data() + v.size();
	const auto [ptr, ec] = std::from_chars(v.data(), end, out);
	if (ec != std::errc() || ptr != end || v.empty())
		badIniValue(key, v, "an integer in range");
	return out;
}

inline bool parseIniBool(const std::string& key, const std::string& v)
{
	if (v == "true" || v == "1" || v == "yes") return true;
	if (v == "false" || v == "0" || v == "no") return false;
	badIniValue(key, v, "true or false");
}

inline std::string formatIni(double v)
{
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), v);
	return std::string(buf, r.ptr);
}
inline std::string formatIni(bool v) { return v ? "true" : "false"; }
template <typename I, typename = std::enable_if_t<std::is_integral_v<I>>>
std::string formatIni(I v)
{
	return std::to_string(v);
}

/** One INI key of an options struct T: its name, comment, parser, printer. */
template <typename T>
struct IniKey
{
	std::string name, doc;
	std::function<void(T&, const std::string&)> set;
	std::function<std::string(const T&)> get;
};

/** A key for a double, integer or bool member. */
template <typename T, typename M>
IniKey<T> iniKey(const char* name, M T::*member, const char* doc)
{
	return {name, doc,
		[member, name](T& o, const std::string& v) {
			if constexpr (std::is_same_v<M, double>)
				o.*member = parseIniDouble(name, v);
			else if constexpr (std::is_same_v<M, bool>)
				o.*member = parseIniBool(name, v);
			else
				o.*member = parseIniInteger<M>(name, v);
		},
		[member](const T& o) { return formatIni(o.*member); }};
}

/** A key for a std::string member (the value as written, comment and blanks
 * stripped). */
template <typename T>
IniKey<T> iniStringKey(const char* name, std::string T::*member, const char* doc)
{
	return {name, doc, [member](T& o, const std::string& v) { o.*member = v; },
		[member](const T& o) { return o.*member; }};
}

/** Reads the keys of `section` present in `source` into `o`; throws for an
 * unknown key or a bad value. */
template <typename T>
void loadIni(
	T& o, const std::vector<IniKey<T>>& defs,
	const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	std::vector<std::string> present;
	source.getAllKeys(section, present);
	for (const std::string& raw_key : present)
	{
		const std::string k = cleanIniValue(raw_key);
		const auto it = std::find_if(defs.begin(), defs.end(),
			[&](const IniKey<T>& d) { return d.name == k; });
		if (it == defs.end())
			throw std::invalid_argument(
				k + ": unknown key in section [" + section + "]");
		it->set(o, cleanIniValue(source.read_string(section, raw_key, "")));
	}
}

template <typename T>
void saveIni(
	const T& o, const std::vector<IniKey<T>>& defs,
	mrpt::config::CConfigFileBase& target, const std::string& section)
{
	for (const auto& d : defs)
		target.write(section, d.name, d.get(o), 24, 12, d.doc);
}

template <typename T>
std::vector<std::string> iniKeyNames(const std::vector<IniKey<T>>& defs)
{
	std::vector<std::string> out;
	for (const auto& d : defs) out.push_back(d.name);
	return out;
}

/** (key, value as saveIni() writes it) for every key of `defs`, in order. */
template <typename T>
std::vector<std::pair<std::string, std::string>> iniValues(const T& o, const std::vector<IniKey<T>>& defs)
{
	std::vector<std::pair<std::string, std::string>> out;
	for (const auto& d : defs) out.emplace_back(d.name, d.get(o));
	return out;
}

/** v is finite and in [lo, hi]. */
inline bool finiteIn(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

inline void requireOption(bool ok, const char* key, const std::string& what)
{
	if (!ok) throw std::invalid_argument(std::string(key) + ": " + what);
}

}  // namespace mrpt_rpv::detail
