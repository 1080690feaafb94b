// CSV and GeoJSON vector maps: written, read back, and read from others.
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>

#include "io_test_util.h"

using namespace mrpt_rpv::io;
using rpv_io_test::TempDir;
using rpv_io_test::writeFile;

namespace
{
SegmentFile sampleFile()
{
	SegmentFile f;
	f.segments = rpv_io_test::sampleSegments();
	f.meta["source"] = "maps/a b.yaml";
	f.meta["frame"] = "mrpt (x_min -8)";
	f.meta["options"] = "mode=weighted seed=3";
	return f;
}

std::string errorOf(const std::string& path)
{
	try
	{
		readSegments(path);
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "(no error)";
}
}  // namespace

TEST(SegmentsCsv, RoundTripTo1e6WithMetadata)
{
	TempDir d;
	const SegmentFile f = sampleFile();
	writeSegmentsCsv(d / "s.csv", f);
	const SegmentFile r = readSegmentsCsv(d / "s.csv");
	rpv_io_test::expectSameSegments(f.segments, r.segments, 1e-6);
	EXPECT_EQ(r.meta, f.meta);
	const std::string text = rpv_io_test::readFile(d / "s.csv");
	EXPECT_EQ(text.rfind("# source: maps/a b.yaml\n", 0), 0u);  // source first
	EXPECT_NE(text.find("\nx1,y1,x2,y2\n"), std::string::npos);
	EXPECT_NE(text.find("\n-1.2345678,0.1,2.5,0.1\n"), std::string::npos);
}

TEST(SegmentsCsv, EmptyListRoundTrips)
{
	TempDir d;
	writeSegmentsCsv(d / "e.csv", {});
	EXPECT_TRUE(readSegmentsCsv(d / "e.csv").segments.empty());
}

TEST(SegmentsCsv, ReadsForeignFilesAndReportsBadLines)
{
	TempDir d;
	writeFile(d / "a.csv", "\n# made by hand\n1, 2, 3, 4, extra\n\n+5,6e-1,-7,8\n");
	const auto a = readSegmentsCsv(d / "a.csv");
	rpv_io_test::expectSameSegments(a.segments, {{{1, 2}, {3, 4}}, {{5, 0.6}, {-7, 8}}});
	writeFile(d / "b.csv", "x1,y1,x2,y2\n1,2,3\n");
	EXPECT_NE(errorOf(d / "b.csv").find("b.csv:2: expected 4 numbers"), std::string::npos);
	writeFile(d / "c.csv", "1,2,3,4\n1,2,abc,4\n");
	EXPECT_NE(errorOf(d / "c.csv").find("c.csv:2: 'abc' is not a finite number"), std::string::npos);
	writeFile(d / "e.csv", "1,2,3,nan\n");
	EXPECT_NE(errorOf(d / "e.csv").find("e.csv:1:"), std::string::npos);
	EXPECT_NE(errorOf(d / "missing.csv").find("no such file"), std::string::npos);
}

TEST(SegmentsGeoJson, RoundTripTo1e6WithProperties)
{
	TempDir d;
	const SegmentFile f = sampleFile();
	writeSegmentsGeoJson(d / "s.geojson", f);
	const SegmentFile r = readSegmentsGeoJson(d / "s.geojson");
	rpv_io_test::expectSameSegments(f.segments, r.segments, 1e-6);
	EXPECT_EQ(r.meta, f.meta);
	const auto j = nlohmann::json::parse(rpv_io_test::readFile(d / "s.geojson"));
	EXPECT_EQ(j["type"], "FeatureCollection");
	ASSERT_EQ(j["features"].size(), f.segments.size());
	const auto& p = j["features"][0]["properties"];
	EXPECT_EQ(p["id"], 0);
	EXPECT_NEAR(p["length_m"].get<double>(), f.segments[0].length(), 1e-9);
	EXPECT_NEAR(p["angle_deg"].get<double>(), 0.0, 1e-9);
	EXPECT_NEAR(j["features"][1]["properties"]["angle_deg"].get<double>(), 90.0, 1e-9);
	EXPECT_EQ(j["features"][0]["geometry"]["type"], "LineString");
}

TEST(SegmentsGeoJson, ReadsOtherGeometriesAndRejectsBadJson)
{
	TempDir d;
	writeFile(d / "m.json", R"({"type":"Feature","geometry":{"type":"MultiLineString",
		"coordinates":[[[0,0],[1,0],[1,1]],[[5,5],[6,6]]]},"properties":{}})");
	rpv_io_test::expectSameSegments(readSegments(d / "m.json").segments,
		{{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}, {{5, 5}, {6, 6}}});
	writeFile(d / "g.json", R"( {"type":"LineString","coordinates":[[1,2],[3,4]]})");
	EXPECT_EQ(readSegments(d / "g.json").segments.size(), 1u);
	writeFile(d / "p.geojson", R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Point","coordinates":[1,2]}}]})");
	EXPECT_TRUE(readSegments(d / "p.geojson").segments.empty());
	writeFile(d / "bad.geojson", "{ not json");
	EXPECT_NE(errorOf(d / "bad.geojson").find("bad.geojson: not valid JSON"), std::string::npos);
	writeFile(d / "bad2.geojson", R"({"type":"LineString","coordinates":[[1,"x"],[3,4]]})");
	EXPECT_NE(errorOf(d / "bad2.geojson").find("[x, y] pair"), std::string::npos);
}

TEST(SegmentsIo, RoundNanoAndAngles)
{
	EXPECT_EQ(roundNano(1.00000000049), 1.0);
	EXPECT_EQ(roundNano(-1e-12), 0.0);
	EXPECT_NEAR(angleDegrees({{0, 0}, {-1, -1}}), 45.0, 1e-12);
	EXPECT_NEAR(angleDegrees({{0, 0}, {1, -1}}), 135.0, 1e-12);
	EXPECT_NEAR(angleDegrees({{0, 0}, {-1, 0}}), 0.0, 1e-12);
}
