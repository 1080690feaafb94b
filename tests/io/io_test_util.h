// Helpers of the I/O tests: temporary folders, small files, a minimal XML
// well-formedness check and a DXF group reader.
#pragma once

#include <gtest/gtest.h>
#include <mrpt/math/TSegment2D.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rpv_io_test
{
namespace fs = std::filesystem;

/** A fresh folder under /tmp, removed with its contents at the end. */
class TempDir
{
   public:
	TempDir()
	{
		std::string t = (fs::temp_directory_path() / "rpv-io-test-XXXXXX").string();
		if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
		m_path = t;
	}
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(m_path, ec);
	}
	TempDir(const TempDir&) = delete;
	TempDir& operator=(const TempDir&) = delete;
	std::string path() const { return m_path.string(); }
	std::string operator/(const std::string& name) const { return (m_path / name).string(); }
	/** Names of the files in the folder (not recursive), sorted. */
	std::vector<std::string> files() const
	{
		std::vector<std::string> out;
		for (const auto& e : fs::directory_iterator(m_path)) out.push_back(e.path().filename().string());
		std::sort(out.begin(), out.end());
		return out;
	}

   private:
	fs::path m_path;
};

inline void writeFile(const std::string& path, const std::string& text)
{
	std::ofstream f(path, std::ios::binary);
	f << text;
}

inline std::string readFile(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

/** A few segments with non-integer coordinates, some negative. */
inline std::vector<mrpt::math::TSegment2D> sampleSegments()
{
	return {{{-1.2345678, 0.1}, {2.5, 0.1}}, {{0.333333333, -2.71828}, {0.333333333, 1.41421356}},
		{{3.14159265, 2.0}, {-0.5, -0.75}}, {{1e-7, 5.0}, {1.0000001, 5.0000002}}};
}

inline void expectSameSegments(
	const std::vector<mrpt::math::TSegment2D>& a, const std::vector<mrpt::math::TSegment2D>& b, double tol = 1e-6)
{
	ASSERT_EQ(a.size(), b.size());
	for (size_t i = 0; i < a.size(); i++)
	{
		EXPECT_NEAR(a[i].point1.x, b[i].point1.x, tol) << "segment " << i;
		EXPECT_NEAR(a[i].point1.y, b[i].point1.y, tol) << "segment " << i;
		EXPECT_NEAR(a[i].point2.x, b[i].point2.x, tol) << "segment " << i;
		EXPECT_NEAR(a[i].point2.y, b[i].point2.y, tol) << "segment " << i;
	}
}

/** One XML element as the minimal parser saw it. */
struct XmlElement
{
	std::string name;
	std::vector<std::pair<std::string, std::string>> attributes;
	std::string attr(const std::string& k) const
	{
		for (const auto& [n, v] : attributes)
			if (n == k) return v;
		return "";
	}
};

/** Checks that `xml` is well-formed (one root, balanced tags, quoted
 * attributes, no stray '<' or '&'); returns the elements in document order.
 * Adds a gtest failure and returns what it got on the first error. */
inline std::vector<XmlElement> parseXml(const std::string& xml)
{
	std::vector<XmlElement> out;
	std::vector<std::string> open;
	size_t i = 0, roots = 0;
	auto fail = [&](const std::string& what) {
		ADD_FAILURE() << "XML: " << what << " at offset " << i;
		return out;
	};
	auto nameChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '-' || c == '_' || c == '.'; };
	while (i < xml.size())
	{
		if (xml[i] != '<')
		{
			if (xml[i] == '&')
			{
				const auto semi = xml.find(';', i);
				const std::string ent = xml.substr(i, semi == std::string::npos ? 0 : semi - i + 1);
				if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
					return fail("bad entity");
			}
			if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i]))) return fail("text outside the root");
			i++;
			continue;
		}
		if (xml.compare(i, 4, "<!--") == 0)
		{
			i = xml.find("-->", i);
			if (i == std::string::npos) return fail("unclosed comment");
			i += 3;
			continue;
		}
		if (xml.compare(i, 2, "<?") == 0)
		{
			i = xml.find("?>", i);
			if (i == std::string::npos) return fail("unclosed declaration");
			i += 2;
			continue;
		}
		const bool closing = xml[i + 1] == '/';
		size_t j = i + (closing ? 2 : 1);
		std::string name;
		while (j < xml.size() && nameChar(xml[j])) name += xml[j++];
		if (name.empty()) return fail("tag without a name");
		XmlElement el{name, {}};
		for (;;)
		{
			while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) j++;
			if (j >= xml.size()) return fail("unclosed tag");
			if (xml[j] == '>' || xml.compare(j, 2, "/>") == 0) break;
			if (closing) return fail("attribute in a closing tag");
			std::string an;
			while (j < xml.size() && nameChar(xml[j])) an += xml[j++];
			if (an.empty() || xml[j] != '=' || (xml[j + 1] != '"' && xml[j + 1] != '\'')) return fail("bad attribute");
			const char q = xml[j + 1];
			const auto end = xml.find(q, j + 2);
			if (end == std::string::npos) return fail("unclosed attribute value");
			const std::string v = xml.substr(j + 2, end - j - 2);
			if (v.find('<') != std::string::npos) return fail("'<' in an attribute");
			el.attributes.emplace_back(an, v);
			j = end + 1;
		}
		const bool self = xml[j] == '/';
		i = j + (self ? 2 : 1);
		if (closing)
		{
			if (open.empty() || open.back() != name) return fail("mismatched </" + name + ">");
			open.pop_back();
			continue;
		}
		if (open.empty() && ++roots > 1) return fail("second root element");
		out.push_back(el);
		if (!self) open.push_back(name);
	}
	if (!open.empty()) return fail("unclosed <" + open.back() + ">");
	if (roots != 1) return fail("no root element");
	return out;
}

/** A DXF file as (group code, value) pairs; fails if it is not pairs of a
 * numeric code line and a value line. */
inline std::vector<std::pair<int, std::string>> dxfGroups(const std::string& text)
{
	std::vector<std::pair<int, std::string>> g;
	std::istringstream in(text);
	std::string code, value;
	while (std::getline(in, code))
	{
		if (!std::getline(in, value))
		{
			ADD_FAILURE() << "DXF: a group code without a value: '" << code << "'";
			return g;
		}
		if (!value.empty() && value.back() == '\r') value.pop_back();
		size_t pos = 0;
		int c = 0;
		try
		{
			c = std::stoi(code, &pos);
		}
		catch (const std::exception&)
		{
			pos = 0;
		}
		const auto rest = code.find_first_not_of(" \r", pos);
		if (pos == 0 || rest != std::string::npos)
		{
			ADD_FAILURE() << "DXF: group code '" << code << "' is not an integer";
			return g;
		}
		g.emplace_back(c, value);
	}
	return g;
}

}  // namespace rpv_io_test
