// ROS map_server YAML: the keys, their errors, and the pixel semantics.
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/frame.h>
#include <mrpt_rpv/io/map_loader.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.h"
#include "test_util.h"

using namespace mrpt_rpv::io;
using rpv_io_test::TempDir;
using rpv_io_test::writeFile;

namespace
{
std::string errorOf(const std::string& yaml_path)
{
	try
	{
		loadRosYaml(yaml_path);
	}
	catch (const InputError& e)
	{
		return e.what();
	}
	return "(no error)";
}

/** A 1 x 8 grey ramp and a YAML naming it with the given extra lines. */
std::string rampYaml(const TempDir& d, const std::string& extra)
{
	cv::Mat img(1, 8, CV_8UC1);
	const int vals[8] = {0, 50, 100, 127, 150, 205, 230, 255};
	for (int i = 0; i < 8; i++) img.at<uint8_t>(0, i) = uint8_t(vals[i]);
	cv::imwrite(d / "ramp.pgm", img);
	writeFile(d / "ramp.yaml", "image: ramp.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n" + extra);
	return d / "ramp.yaml";
}

void expectSameAsMrptLoader(const std::string& yaml)
{
	mrpt::maps::COccupancyGridMap2D ref;
	ASSERT_TRUE(ref.loadFromROSMapServerYAML(yaml));
	const LoadedMap m = loadRosYaml(yaml);
	ASSERT_EQ(m.grid.getSizeX(), ref.getSizeX());
	ASSERT_EQ(m.grid.getSizeY(), ref.getSizeY());
	EXPECT_FLOAT_EQ(m.grid.getXMin(), ref.getXMin());
	EXPECT_FLOAT_EQ(m.grid.getYMin(), ref.getYMin());
	EXPECT_FLOAT_EQ(m.grid.getResolution(), ref.getResolution());
	size_t differ = 0;
	for (unsigned y = 0; y < ref.getSizeY(); y++)
		for (unsigned x = 0; x < ref.getSizeX(); x++)
			differ += std::abs(m.grid.getCell(int(x), int(y)) - ref.getCell(int(x), int(y))) > 0.02f;
	EXPECT_EQ(differ, 0u) << yaml;
}
}  // namespace

TEST(PixelOccupancy, TrinaryThresholdsAreStrict)
{
	ImageParams p;  // 0.65 / 0.196
	EXPECT_EQ(pixelOccupancy(0, 255, p), 1.0);
	EXPECT_EQ(pixelOccupancy(254, 255, p), 0.0);
	EXPECT_EQ(pixelOccupancy(205, 255, p), 0.5);  // occ = 0.196: not < free_thresh
	EXPECT_EQ(pixelOccupancy(206, 255, p), 0.0);
	EXPECT_EQ(pixelOccupancy(90, 255, p), 0.5);	 // occ = 0.647
	EXPECT_EQ(pixelOccupancy(89, 255, p), 1.0);	 // occ = 0.651
	EXPECT_EQ(pixelOccupancy(0, 0, p), 1.0);  // trinary ignores alpha
}

TEST(PixelOccupancy, NegateSwapsBlackAndWhite)
{
	ImageParams p;
	p.negate = true;
	EXPECT_EQ(pixelOccupancy(255, 255, p), 1.0);
	EXPECT_EQ(pixelOccupancy(0, 255, p), 0.0);
	p.mode = ImageMode::Raw;
	EXPECT_DOUBLE_EQ(pixelOccupancy(255 - 40, 255, p), 0.40);
}

TEST(PixelOccupancy, ScaleRosInterpolatesBetweenThresholdsAndUsesAlpha)
{
	ImageParams p;
	p.mode = ImageMode::Scale;
	p.scale = ScaleSemantics::Ros;
	EXPECT_EQ(pixelOccupancy(0, 255, p), 1.0);
	EXPECT_EQ(pixelOccupancy(255, 255, p), 0.0);
	const double occ = (255.0 - 127) / 255;
	EXPECT_NEAR(pixelOccupancy(127, 255, p), (occ - 0.196) / (0.65 - 0.196), 1e-12);  // about 0.67
	EXPECT_EQ(pixelOccupancy(0, 0, p), 0.5);  // transparent = unknown
	p.occupied_thresh = p.free_thresh = 0.5;
	EXPECT_EQ(pixelOccupancy(127, 255, p), 1.0);  // occ 0.502 > 0.5
}

TEST(PixelOccupancy, ScaleMrptIsTheGreyLevelClamped)
{
	ImageParams p;
	p.mode = ImageMode::Scale;
	EXPECT_NEAR(pixelOccupancy(127, 255, p), 128.0 / 255, 1e-12);
	EXPECT_NEAR(pixelOccupancy(0, 255, p), 0.99, 1e-12);
	EXPECT_NEAR(pixelOccupancy(255, 255, p), 0.01, 1e-12);
	EXPECT_NEAR(pixelOccupancy(255, 0, p), 0.01, 1e-12);  // alpha ignored
}

TEST(PixelOccupancy, RawIsPercent)
{
	ImageParams p;
	p.mode = ImageMode::Raw;
	EXPECT_EQ(pixelOccupancy(0, 255, p), 0.0);
	EXPECT_EQ(pixelOccupancy(100, 255, p), 1.0);
	EXPECT_DOUBLE_EQ(pixelOccupancy(65, 255, p), 0.65);
	EXPECT_EQ(pixelOccupancy(101, 255, p), 0.5);
	EXPECT_EQ(pixelOccupancy(255, 255, p), 0.5);  // -1 in a ROS OccupancyGrid
}

TEST(RosYaml, TrinaryMatchesMrptLoaderOnTheBundledMaps)
{
	for (const char* m : {"lse_arena.yaml", "raw_exhibition.yaml", "mrpt_map_pgm_32.yaml"})
		expectSameAsMrptLoader(rpv_test::mapPath(m));
}

TEST(RosYaml, ScaleWithMrptSemanticsMatchesMrptLoader)
{
	TempDir d;
	expectSameAsMrptLoader(rampYaml(d, "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n"));
	expectSameAsMrptLoader(rampYaml(d, "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n"));
}

TEST(RosYaml, TrinaryVersusScaleVersusRaw)
{
	TempDir d;
	const auto occ = [](const LoadedMap& m, int x) { return 1.0 - m.grid.getCell(x, 0); };
	const LoadedMap tri = loadRosYaml(rampYaml(d, "mode: trinary\n"));
	EXPECT_NEAR(occ(tri, 3), 0.5, 0.01);  // grey 127: unknown
	EXPECT_NEAR(occ(tri, 1), 1.0, 0.01);  // grey 50: occ 0.80
	EXPECT_NEAR(occ(tri, 6), 0.0, 0.01);  // grey 230: occ 0.10
	const LoadedMap mrpt = loadRosYaml(rampYaml(d, "mode: scale\n"), ScaleSemantics::Mrpt);
	EXPECT_NEAR(occ(mrpt, 3), 0.5, 0.02);
	EXPECT_NEAR(occ(mrpt, 1), 0.80, 0.02);
	const LoadedMap ros = loadRosYaml(rampYaml(d, "mode: scale\n"), ScaleSemantics::Ros);
	EXPECT_NEAR(occ(ros, 3), 0.674, 0.02);	// ROS: mid-grey is 67 % occupied
	EXPECT_NEAR(occ(ros, 1), 1.0, 0.01);
	const LoadedMap raw = loadRosYaml(rampYaml(d, "mode: raw\n"));
	EXPECT_NEAR(occ(raw, 1), 0.50, 0.02);  // grey 50 = 50 %
	EXPECT_NEAR(occ(raw, 2), 1.00, 0.01);  // grey 100 = 100 %
	EXPECT_NEAR(occ(raw, 3), 0.5, 0.01);  // grey 127: unknown
	EXPECT_EQ(raw.info.image.mode, ImageMode::Raw);
}

TEST(RosYaml, NegateAndThresholdsAreRead)
{
	TempDir d;
	const LoadedMap m = loadRosYaml(rampYaml(d, "negate: 1\noccupied_thresh: 0.9\nfree_thresh: 0.05\n"));
	EXPECT_TRUE(m.info.image.negate);
	EXPECT_DOUBLE_EQ(m.info.image.occupied_thresh, 0.9);
	EXPECT_DOUBLE_EQ(m.info.image.free_thresh, 0.05);
	EXPECT_NEAR(1.0 - m.grid.getCell(7, 0), 1.0, 0.01);	 // white = occupied
	EXPECT_NEAR(1.0 - m.grid.getCell(0, 0), 0.0, 0.01);
	EXPECT_NEAR(1.0 - m.grid.getCell(6, 0), 1.0, 0.01);	 // grey 230: occ 0.902 > 0.9
	EXPECT_NEAR(1.0 - m.grid.getCell(5, 0), 0.5, 0.01);	 // grey 205: occ 0.80
	EXPECT_TRUE(m.info.warnings.empty());
}

TEST(RosYaml, MissingThresholdsDefaultWithWarnings)
{
	TempDir d;
	const LoadedMap m = loadRosYaml(rampYaml(d, ""));
	EXPECT_DOUBLE_EQ(m.info.image.occupied_thresh, 0.65);
	EXPECT_DOUBLE_EQ(m.info.image.free_thresh, 0.196);
	EXPECT_EQ(m.info.warnings.size(), 2u);
}

TEST(RosYaml, BadKeysAreClearErrors)
{
	TempDir d;
	cv::imwrite(d / "m.pgm", cv::Mat(4, 4, CV_8UC1, cv::Scalar(254)));
	auto yaml = [&](const std::string& name, const std::string& text) {
		writeFile(d / name, text);
		return errorOf(d / name);
	};
	EXPECT_NE(yaml("a.yaml", "image: m.pgm\norigin: [0, 0, 0]\n").find("'resolution' is missing"), std::string::npos);
	EXPECT_NE(yaml("b.yaml", "image: gone.pgm\nresolution: 0.05\n").find("gone.pgm' not found"), std::string::npos);
	EXPECT_NE(yaml("c.yaml", "image: m.pgm\nresolution: -0.05\n").find("resolution must be a finite number > 0"), std::string::npos);
	EXPECT_NE(yaml("d.yaml", "image: m.pgm\nresolution: 0\n").find("resolution must be"), std::string::npos);
	EXPECT_NE(yaml("e.yaml", "image: m.pgm\nresolution: .nan\n").find("resolution"), std::string::npos);
	EXPECT_NE(yaml("f.yaml", "image: m.pgm\nresolution: abc\n").find("'abc' is not a number"), std::string::npos);
	EXPECT_NE(yaml("g.yaml", "resolution: 0.05\n").find("'image' is missing"), std::string::npos);
	EXPECT_NE(yaml("h.yaml", "image: m.pgm\nresolution: 0.05\nmode: fancy\n").find("'mode'"), std::string::npos);
	EXPECT_NE(yaml("i.yaml", "image: m.pgm\nresolution: 0.05\norigin: [1]\n").find("'origin'"), std::string::npos);
	EXPECT_NE(yaml("j.yaml", "image: m.pgm\nresolution: 0.05\nfree_thresh: 0.9\noccupied_thresh: 0.1\n").find("free_thresh"), std::string::npos);
	EXPECT_NE(yaml("k.yaml", "image: m.pgm\nresolution: 0.05\nnegate: maybe\n").find("'negate'"), std::string::npos);
	EXPECT_NE(yaml("l.yaml", "- just\n- a list\n").find("not a ROS map_server YAML"), std::string::npos);
	EXPECT_NE(yaml("m.yaml", "").find("empty file"), std::string::npos);
	writeFile(d / "n.pgm", "not an image at all");
	EXPECT_NE(yaml("n.yaml", "image: n.pgm\nresolution: 0.05\n").find("not a readable image"), std::string::npos);
	// every message names the YAML
	EXPECT_NE(errorOf(d / "c.yaml").find("c.yaml"), std::string::npos);
}

TEST(RosYaml, ImageIsRelativeToTheYamlFolder)
{
	TempDir d;
	std::filesystem::create_directories(d / "maps/img");
	cv::imwrite(d / "maps/img/m.pgm", cv::Mat(4, 4, CV_8UC1, cv::Scalar(254)));
	writeFile(d / "maps/m.yaml", "image: img/m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
	const LoadedMap m = loadMap(d / "maps/m.yaml");
	EXPECT_EQ(m.info.format, MapFormat::RosYaml);
	EXPECT_EQ(m.grid.getSizeX(), 4u);
	EXPECT_EQ(std::filesystem::path(m.info.image_path), std::filesystem::path(d / "maps/img/m.pgm"));
}

TEST(RosYaml, OffGridOriginAndYawGiveWarningsAndAnExactYamlFrame)
{
	TempDir d;
	cv::imwrite(d / "m.pgm", cv::Mat(10, 20, CV_8UC1, cv::Scalar(254)));
	writeFile(d / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [-8.123, 2.011, 0.5]\n"
							"occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
	const LoadedMap m = loadRosYaml(d / "m.yaml");
	EXPECT_NEAR(m.grid.getXMin(), -8.10, 1e-5);
	EXPECT_NEAR(m.grid.getYMin(), 2.00, 1e-5);
	EXPECT_EQ(m.info.warnings.size(), 3u);	// x, y snapped; yaw not applied
	EXPECT_NEAR(m.info.origin.phi, 0.5, 1e-12);
	// MRPT frame: identity. YAML frame: the centre of cell (cx, cy) is at
	// origin + R(yaw) ((cx + 0.5) res, (cy + 0.5) res).
	EXPECT_TRUE(frameTransform(m.info, m.grid, OutputFrame::Mrpt).isIdentity());
	const FrameTransform t = frameTransform(m.info, m.grid, OutputFrame::Yaml);
	for (auto [cx, cy] : {std::pair{0, 0}, {19, 9}, {7, 3}})
	{
		const auto p = t.apply(mrpt::math::TPoint2D(m.grid.idx2x(cx), m.grid.idx2y(cy)));
		const double lx = (cx + 0.5) * 0.05, ly = (cy + 0.5) * 0.05, c = std::cos(0.5), s = std::sin(0.5);
		EXPECT_NEAR(p.x, -8.123 + c * lx - s * ly, 1e-6);
		EXPECT_NEAR(p.y, 2.011 + s * lx + c * ly, 1e-6);
	}
}

TEST(RosYaml, CommentsQuotesAndShortOrigin)
{
	TempDir d;
	cv::imwrite(d / "m.png", cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)));
	writeFile(d / "m.yaml", "# a comment\nimage: \"m.png\"\nresolution: '0.25'  # metres\norigin:  [1.5, -0.5]\nnegate: false\n");
	const LoadedMap m = loadRosYaml(d / "m.yaml");
	EXPECT_NEAR(m.grid.getResolution(), 0.25, 1e-6);
	EXPECT_NEAR(m.grid.getXMin(), 1.5, 1e-6);
	EXPECT_NEAR(m.grid.getYMin(), -0.5, 1e-6);
	EXPECT_LT(m.grid.getCell(1, 1), 0.01f);
}
