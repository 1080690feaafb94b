// Every output format, parsed back: SVG and DXF well-formed, the scene
// loads with MRPT, the report holds every option, pictures are north up.
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "io_test_util.h"
#include "test_util.h"

using namespace mrpt_rpv::io;
using rpv_io_test::TempDir;

namespace
{
/** A 60 x 40 grid at 0.05 with lower-left corner (-1.35, 2.2): a wall along
 * the top row and one along column 10; the two matching segments. */
struct Fixture
{
	mrpt::maps::COccupancyGridMap2D grid = rpv_test::makeGrid(60, 40, 0.05, -1.35, 2.2, 1.0f);
	MapInfo info;
	mrpt_rpv::Options options;
	mrpt_rpv::Result result;
	ExportData data;

	Fixture()
	{
		for (int x = 0; x < 60; x++) rpv_test::setOcc(grid, x, 39, 1.0f);
		for (int y = 0; y < 40; y++) rpv_test::setOcc(grid, 10, y, 1.0f);
		info.path = "maps/fixture.yaml";
		info.format = MapFormat::RosYaml;
		info.has_origin = true;
		info.origin = {-1.35, 2.2, 0};
		result.segments = {{{grid.idx2x(0), grid.idx2y(39)}, {grid.idx2x(59), grid.idx2y(39)}},
			{{grid.idx2x(10), grid.idx2y(0)}, {grid.idx2x(10), grid.idx2y(39)}}};
		result.generations = 3;
		result.trace = {{0, 0.0, 50, 80}, {1, 0.1, 30, 60}, {3, 0.2, 10, 20}};
		data.grid = &grid;
		data.map = &info;
		data.segments = result.segments;
		data.frame = frameTransform(info, grid, OutputFrame::Mrpt);
		data.options = &options;
		data.result = &result;
		data.quality = mrpt_rpv::evaluateQuality(grid, result.segments);
		data.tool = "test";
	}
};

std::vector<double> numbers(const std::string& s)
{
	std::vector<double> v;
	std::istringstream in(s);
	for (double x; in >> x;) v.push_back(x);
	return v;
}
}  // namespace

TEST(Outputs, FormatByExtension)
{
	EXPECT_EQ(outputFormatOf("a.csv"), OutputFormat::Csv);
	EXPECT_EQ(outputFormatOf("dir.x/a.GeoJSON"), OutputFormat::GeoJson);
	EXPECT_EQ(outputFormatOf("a.svg"), OutputFormat::Svg);
	EXPECT_EQ(outputFormatOf("a.PNG"), OutputFormat::Png);
	EXPECT_EQ(outputFormatOf("a.dxf"), OutputFormat::Dxf);
	EXPECT_EQ(outputFormatOf("a.3Dscene"), OutputFormat::Scene);
	EXPECT_EQ(outputFormatOf("a.3dscene"), OutputFormat::Scene);
	EXPECT_EQ(outputFormatOf("a.json"), OutputFormat::Report);
	EXPECT_EQ(outputFormatOf("a.sdf"), OutputFormat::SdfWorld);
	EXPECT_EQ(outputFormatOf("a.WORLD"), OutputFormat::SdfWorld);
	EXPECT_EQ(outputFormatOf("a.building.yaml"), OutputFormat::RmfBuilding);
	EXPECT_EQ(outputFormatOf("a.nav2.yaml"), OutputFormat::Nav2Zones);
	EXPECT_EQ(outputFormatOf("a.route.geojson"), OutputFormat::RouteGraph);
	EXPECT_EQ(outputFormatOf("route.geojson"), OutputFormat::GeoJson);	// nothing before the extension
	for (const char* bad : {"a.txt", "a", "a.csv.bak", ".csv", "a.yaml", ".building.yaml"})
		EXPECT_THROW(outputFormatOf(bad), InputError) << bad;
	EXPECT_THROW(checkPlotPath("p.jpg"), InputError);
	EXPECT_NO_THROW(checkPlotPath("p.svg"));
}

TEST(Outputs, CsvAndGeoJsonCarrySourceFrameAndOptions)
{
	TempDir d;
	Fixture f;
	writeOutput(d / "a.csv", f.data);
	writeOutput(d / "a.geojson", f.data);
	for (const char* name : {"a.csv", "a.geojson"})
	{
		const SegmentFile r = readSegments(d / name);
		rpv_io_test::expectSameSegments(f.data.segments, r.segments, 1e-6);
		EXPECT_EQ(r.meta.at("source"), "maps/fixture.yaml");
		EXPECT_NE(r.meta.at("frame").find("mrpt"), std::string::npos);
		EXPECT_EQ(r.meta.at("options"), optionsSummary(f.options));
	}
}

TEST(Outputs, SvgIsWellFormedMetricAndYUp)
{
	TempDir d;
	Fixture f;
	writeOutput(d / "a.svg", f.data);
	const auto els = rpv_io_test::parseXml(rpv_io_test::readFile(d / "a.svg"));
	ASSERT_FALSE(els.empty());
	EXPECT_EQ(els[0].name, "svg");
	// viewBox in metres, in SVG's y-down coordinates: covers the grid.
	const auto vb = numbers(els[0].attr("viewBox"));
	ASSERT_EQ(vb.size(), 4u);
	EXPECT_LE(vb[0], -1.35);
	EXPECT_GE(vb[0] + vb[2], -1.35 + 3.0);
	EXPECT_LE(vb[1], -(2.2 + 2.0));	 // top = -y_max
	EXPECT_GE(vb[1] + vb[3], -2.2);
	std::vector<mrpt::math::TSegment2D> lines;
	bool flipped = false, image = false;
	for (const auto& e : els)
	{
		if (e.name == "g" && e.attr("transform") == "scale(1,-1)") flipped = true;
		if (e.name == "image")
		{
			image = true;
			EXPECT_EQ(e.attr("xlink:href").rfind("data:image/png;base64,", 0), 0u);
			const auto m = numbers(e.attr("transform").substr(7));
			const std::vector<double> expected{1, 0, 0, -1, -1.35, 4.2};  // (u, v) -> (x_min + u, y_max - v)
			ASSERT_EQ(m.size(), expected.size());
			for (size_t i = 0; i < m.size(); i++) EXPECT_NEAR(m[i], expected[i], 1e-6);
		}
		if (e.name == "line")
			lines.push_back({{std::stod(e.attr("x1")), std::stod(e.attr("y1"))}, {std::stod(e.attr("x2")), std::stod(e.attr("y2"))}});
	}
	EXPECT_TRUE(flipped);
	EXPECT_TRUE(image);
	rpv_io_test::expectSameSegments(f.data.segments, lines, 1e-6);
}

TEST(Outputs, SvgInTheYamlFrameRotatesTheGrid)
{
	TempDir d;
	Fixture f;
	f.info.origin = {10.0, -5.0, M_PI / 2};
	f.data.frame = frameTransform(f.info, f.grid, OutputFrame::Yaml);
	writeOutput(d / "r.svg", f.data);
	for (const auto& e : rpv_io_test::parseXml(rpv_io_test::readFile(d / "r.svg")))
		if (e.name == "image")
		{
			// image (u, v) -> (10 + (y_max - y_min) - v ... : a = cos, b = sin, c = sin, d = -cos
			const auto m = numbers(e.attr("transform").substr(7));
			ASSERT_EQ(m.size(), 6u);
			EXPECT_NEAR(m[0], 0, 1e-9);
			EXPECT_NEAR(m[1], 1, 1e-9);
			EXPECT_NEAR(m[2], 1, 1e-9);
			EXPECT_NEAR(m[3], 0, 1e-9);
			const auto tl = f.data.frame.apply({f.grid.getXMin(), f.grid.getYMax()});
			EXPECT_NEAR(m[4], tl.x, 1e-6);
			EXPECT_NEAR(m[5], tl.y, 1e-6);
			EXPECT_NEAR(tl.x, 10.0 - 2.0, 1e-6);  // the top-left corner, rotated 90 deg
			EXPECT_NEAR(tl.y, -5.0, 1e-6);
		}
}

TEST(Outputs, PngOverlayIsNorthUpWithTheSegmentsOnTheWalls)
{
	TempDir d;
	Fixture f;
	writeOutput(d / "a.png", f.data);
	const cv::Mat img = cv::imread(d / "a.png", cv::IMREAD_COLOR);
	ASSERT_FALSE(img.empty());
	const int k = img.cols / 60;
	ASSERT_GE(k, 1);
	EXPECT_EQ(img.cols, 60 * k);
	EXPECT_EQ(img.rows, 40 * k);
	auto red = [&](int col, int row) {
		const cv::Vec3b p = img.at<cv::Vec3b>(row, col);
		return p[2] > 150 && p[1] < 100 && p[0] < 100;
	};
	// The top wall (grid row 39 = max y) is drawn on the top rows of the picture.
	EXPECT_TRUE(red(30 * k + k / 2, k / 2));
	EXPECT_FALSE(red(30 * k + k / 2, img.rows - 1 - k / 2));
	EXPECT_TRUE(red(10 * k + k / 2, 20 * k));
	EXPECT_FALSE(red(40 * k, 20 * k));
}

TEST(Outputs, DxfHasTheR12GroupStructure)
{
	TempDir d;
	Fixture f;
	writeOutput(d / "a.dxf", f.data);
	const auto g = rpv_io_test::dxfGroups(rpv_io_test::readFile(d / "a.dxf"));
	ASSERT_FALSE(g.empty());
	EXPECT_EQ(g.back(), (std::pair<int, std::string>{0, "EOF"}));
	int depth = 0, sections = 0;
	std::vector<mrpt::math::TSegment2D> lines;
	for (size_t i = 0; i < g.size(); i++)
	{
		if (g[i] == std::pair<int, std::string>{0, "SECTION"}) depth++, sections++;
		if (g[i] == std::pair<int, std::string>{0, "ENDSEC"}) depth--;
		EXPECT_GE(depth, 0);
		EXPECT_LE(depth, 1);
		if (g[i] == std::pair<int, std::string>{9, "$ACADVER"})
		{
			EXPECT_EQ(g[i + 1].second, "AC1009");
		}
		if (g[i] != std::pair<int, std::string>{0, "LINE"}) continue;
		std::map<int, double> v;
		for (size_t j = i + 1; j < g.size() && g[j].first != 0; j++)
			if (g[j].first != 8) v[g[j].first] = std::stod(g[j].second);
		EXPECT_EQ(v.size(), 6u);  // 10 20 30 11 21 31
		lines.push_back({{v[10], v[20]}, {v[11], v[21]}});
	}
	EXPECT_EQ(depth, 0);
	EXPECT_EQ(sections, 3);	 // HEADER, TABLES, ENTITIES
	rpv_io_test::expectSameSegments(f.data.segments, lines, 1e-6);
}

TEST(Outputs, SceneLoadsBackWithTheLines)
{
	TempDir d;
	Fixture f;
	writeOutput(d / "a.3Dscene", f.data);
	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(d / "a.3Dscene"));
	const auto lines = scene.getByClass<mrpt::opengl::CSetOfLines>();
	ASSERT_TRUE(lines);
	ASSERT_EQ(lines->size(), f.data.segments.size());
	std::vector<mrpt::math::TSegment2D> got;
	for (const auto& s : *lines) got.push_back({{s.point1.x, s.point1.y}, {s.point2.x, s.point2.y}});
	rpv_io_test::expectSameSegments(f.data.segments, got, 1e-5);
	EXPECT_TRUE(scene.getByName("grid"));
}

TEST(Outputs, ReportHasEveryOptionQualityAndTrace)
{
	TempDir d;
	Fixture f;
	f.options.seed = 77;
	writeOutput(d / "a.json", f.data);
	const auto j = nlohmann::json::parse(rpv_io_test::readFile(d / "a.json"));
	for (const auto& key : mrpt_rpv::Options::keys()) EXPECT_TRUE(j["options"].contains(key)) << key;
	EXPECT_EQ(j["options"].size(), mrpt_rpv::Options::keys().size());
	EXPECT_EQ(j["options"]["seed"], 77);
	EXPECT_EQ(j["input"]["path"], "maps/fixture.yaml");
	EXPECT_EQ(j["input"]["grid"]["width"], 60);
	EXPECT_NEAR(j["quality"]["f1"].get<double>(), f.data.quality.f1, 1e-12);
	EXPECT_GT(f.data.quality.f1, 0.9);
	EXPECT_EQ(j["run"]["generations"], 3);
	EXPECT_EQ(j["run"]["stop_reason"], "max_generations");
	ASSERT_EQ(j["run"]["trace"].size(), 3u);
	EXPECT_EQ(j["run"]["trace"][2]["best_fitness"], 10.0);
}

TEST(Outputs, ReportWithoutSegmentsHasNullCompression)
{
	TempDir d;
	Fixture f;
	f.data.segments.clear();
	f.data.quality = mrpt_rpv::evaluateQuality(f.grid, {});
	writeOutput(d / "a.json", f.data);
	const auto j = nlohmann::json::parse(rpv_io_test::readFile(d / "a.json"));
	EXPECT_TRUE(j["quality"]["compression"].is_null());
}

TEST(Outputs, FitnessPlotSvgAndPng)
{
	TempDir d;
	Fixture f;
	writeFitnessPlot(d / "p.svg", f.data);
	writeFitnessPlot(d / "p.png", f.data);
	int polylines = 0;
	for (const auto& e : rpv_io_test::parseXml(rpv_io_test::readFile(d / "p.svg")))
		if (e.name == "polyline")
		{
			polylines++;
			EXPECT_EQ(numbers(std::regex_replace(e.attr("points"), std::regex(","), " ")).size(), 6u);
		}
	EXPECT_EQ(polylines, 2);
	const cv::Mat img = cv::imread(d / "p.png");
	EXPECT_EQ(img.cols, 800);
	EXPECT_EQ(img.rows, 480);
	EXPECT_THROW(writeFitnessPlot(d / "p.gif", f.data), InputError);
}

TEST(Outputs, NothingIsLeftWhenTheFolderIsMissing)
{
	TempDir d;
	Fixture f;
	EXPECT_THROW(writeOutput(d / "no/such/dir/a.csv", f.data), OutputError);
	EXPECT_THROW(writeOutput(d / "no/a.png", f.data), OutputError);
	EXPECT_EQ(d.files().size(), 0u);
}
