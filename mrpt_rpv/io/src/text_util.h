// Small string helpers shared by the I/O sources (private, not installed).
#pragma once

#include <algorithm>
#include <cctype>
#include <string>

namespace mrpt_rpv::io::detail
{
inline std::string lower(std::string s)
{
	std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
	return s;
}

inline bool endsWith(const std::string& s, const std::string& tail)
{
	return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

inline bool endsWithNoCase(const std::string& s, const std::string& tail)
{
	return endsWith(lower(s), lower(tail));
}

/** Without leading and trailing blanks (spaces, tabs, CR, LF). */
inline std::string trim(const std::string& s)
{
	const auto b = s.find_first_not_of(" \t\r\n");
	if (b == std::string::npos) return "";
	return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/** `s` on one line: line breaks (a newline in a file name) as blanks. */
inline std::string oneLine(std::string s)
{
	for (char& c : s)
		if (c == '\n' || c == '\r') c = ' ';
	return s;
}

/** Text safe inside XML elements and double-quoted attributes. */
inline std::string xmlEscape(const std::string& in)
{
	std::string out;
	for (char c : in)
	{
		if (c == '&') out += "&amp;";
		else if (c == '<') out += "&lt;";
		else if (c == '>') out += "&gt;";
		else if (c == '"') out += "&quot;";
		else out += c;
	}
	return out;
}

}  // namespace mrpt_rpv::io::detail
