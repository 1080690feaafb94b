// .segmentmap[.gz] files (issue 15): written as MRPT writes objects, read
// back by us and by MRPT's own streams, and every bad file a clear error.
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segment_map_file.h>
#include <mrpt_rpv/structure/structure.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <fstream>

#include "io_test_util.h"
#include "test_util.h"

using namespace mrpt_rpv::io;
using mrpt_rpv::CSegmentMap;
using rpv_io_test::TempDir;

namespace
{
CSegmentMap sampleMap()
{
	CSegmentMap m(rpv_io_test::sampleSegments());
	mrpt_rpv::SegmentMapGraph g;
	g.vertices = {{0, 0}, {2, 0}, {2, 1.5}};
	g.walls = {{0, 1}, {1, 2}};
	g.doors = {{0, 2}};
	m.setGraph(g);
	m.likelihoodOptions.LF_stdHit = 0.25;
	return m;
}

std::string errorOf(const std::string& path)
{
	try
	{
		readSegmentMapFile(path);
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "(no error)";
}

std::vector<char> bytesOf(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	return {std::istreambuf_iterator<char>(f), {}};
}

void writeBytes(const std::string& path, const std::vector<char>& b)
{
	std::ofstream f(path, std::ios::binary | std::ios::trunc);
	f.write(b.data(), std::streamsize(b.size()));
}
}  // namespace

TEST(SegmentMapFile, RoundTripsGzipAndPlain)
{
	TempDir d;
	const CSegmentMap m = sampleMap();
	for (const char* name : {"m.segmentmap.gz", "m.segmentmap"})
	{
		writeSegmentMapFile(d / name, m);
		const CSegmentMap r = readSegmentMapFile(d / name);
		EXPECT_EQ(r.segments(), m.segments()) << name;
		EXPECT_TRUE(r.graph() == m.graph()) << name;
		EXPECT_EQ(r.likelihoodOptions.LF_stdHit, 0.25);
	}
	const auto gz = bytesOf(d / "m.segmentmap.gz");
	ASSERT_GE(gz.size(), 2u);
	EXPECT_EQ(uint8_t(gz[0]), 0x1f);
	EXPECT_EQ(uint8_t(gz[1]), 0x8b);
}

TEST(SegmentMapFile, MrptsOwnStreamsReadAndWriteTheSameFiles)
{
	TempDir d;
	const CSegmentMap m = sampleMap();
	writeSegmentMapFile(d / "ours.segmentmap.gz", m);
	{
		mrpt::io::CFileGZInputStream f(d / "ours.segmentmap.gz");
		CSegmentMap r;
		mrpt::serialization::archiveFrom(f) >> r;
		EXPECT_EQ(r.segments(), m.segments());
		EXPECT_TRUE(r.graph() == m.graph());
	}
	{
		mrpt::io::CFileGZOutputStream f(d / "theirs.segmentmap.gz");
		mrpt::serialization::archiveFrom(f) << m;
	}
	const CSegmentMap r = readSegmentMapFile(d / "theirs.segmentmap.gz");
	EXPECT_EQ(r.segments(), m.segments());
}

TEST(SegmentMapFile, BadFilesAreInputErrorsNamingTheProblem)
{
	TempDir d;
	EXPECT_NE(errorOf(d / "missing.segmentmap.gz").find("missing.segmentmap.gz"), std::string::npos);
	rpv_io_test::writeFile(d / "empty.segmentmap", "");
	EXPECT_NE(errorOf(d / "empty.segmentmap").find("empty"), std::string::npos);
	rpv_io_test::writeFile(d / "text.segmentmap", "x1,y1,x2,y2\n0,0,1,1\n");
	EXPECT_NE(errorOf(d / "text.segmentmap").find("not an MRPT archive"), std::string::npos) << errorOf(d / "text.segmentmap");
	// Another MRPT class.
	{
		auto g = rpv_test::makeGrid(10, 10);
		mrpt::io::CFileGZOutputStream f(d / "grid.segmentmap.gz");
		mrpt::serialization::archiveFrom(f) << g;
	}
	EXPECT_NE(errorOf(d / "grid.segmentmap.gz").find("COccupancyGridMap2D"), std::string::npos)
		<< errorOf(d / "grid.segmentmap.gz");
	// Junk after the map.
	writeSegmentMapFile(d / "m.segmentmap", sampleMap());
	auto b = bytesOf(d / "m.segmentmap");
	auto junk = b;
	junk.push_back('x');
	writeBytes(d / "junk.segmentmap", junk);
	EXPECT_NE(errorOf(d / "junk.segmentmap").find("junk"), std::string::npos);
	// Every truncation of the plain file.
	for (size_t n = 1; n < b.size(); n++)
	{
		writeBytes(d / "cut.segmentmap", std::vector<char>(b.begin(), b.begin() + long(n)));
		EXPECT_NE(errorOf(d / "cut.segmentmap"), "(no error)") << "cut at " << n;
	}
	// A truncated gzip file.
	writeSegmentMapFile(d / "m.segmentmap.gz", sampleMap());
	auto gz = bytesOf(d / "m.segmentmap.gz");
	gz.resize(gz.size() / 2);
	writeBytes(d / "cut.segmentmap.gz", gz);
	EXPECT_NE(errorOf(d / "cut.segmentmap.gz"), "(no error)");
	// More data than the limit.
	EXPECT_THROW(readSegmentMapFile(d / "m.segmentmap", 16), InputError);
}

TEST(SegmentMapFile, TheOutputFormatCarriesTheGraphThroughTheFrame)
{
	TempDir d;
	EXPECT_EQ(outputFormatOf("a/b.segmentmap.gz"), OutputFormat::SegmentMap);
	mrpt_rpv::Structure s;
	s.graph.vertices = {{1, 1}, {3, 1}};
	s.graph.walls = {{0, 1}};
	s.doors.push_back({0, 1, 2.0, 0, 0});
	ExportData data;
	data.segments = {mrpt::math::TSegment2D({1, 1}, {3, 1})};
	data.structure = &s;
	data.frame.pose = {10, -5, M_PI / 2};
	writeOutput(d / "o.segmentmap.gz", data);
	const CSegmentMap r = readSegmentMapFile(d / "o.segmentmap.gz");
	ASSERT_EQ(r.size(), 1u);
	ASSERT_EQ(r.graph().vertices.size(), 2u);
	const auto expected = data.frame.apply(mrpt::math::TPoint2D(3, 1));
	EXPECT_NEAR(r.graph().vertices[1].x, expected.x, 1e-12);
	EXPECT_NEAR(r.graph().vertices[1].y, expected.y, 1e-12);
	EXPECT_NEAR(r.segments()[0].point2.x, expected.x, 1e-12);
	EXPECT_EQ(r.graph().doors.size(), 1u);
}
