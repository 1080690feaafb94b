// rpv-convert run as a subprocess: every input and output format, every
// bad input of issue 3 with its exit code, message and no output files,
// SIGINT, --dump-config, --help.
#include <fcntl.h>
#include <geos_c.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "io/io_test_util.h"
#include "test_util.h"

using rpv_io_test::readFile;
using rpv_io_test::TempDir;
using rpv_io_test::writeFile;

namespace
{
const std::string kExe = RPV_CONVERT_EXE;
/** Keep every run short. */
const std::vector<std::string> kFast = {"--max-generations", "200"};

struct AppRun
{
	int code = -1;
	std::string out, err;
};

/** Starts rpv-convert with `args`, stdout/stderr to files in `dir`. */
pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err)
{
	const pid_t pid = fork();
	if (pid == 0)
	{
		const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
		const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
		const int in = open("/dev/null", O_RDONLY);
		dup2(o, 1), dup2(e, 2), dup2(in, 0);
		std::vector<char*> argv{const_cast<char*>(kExe.c_str())};
		for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
		argv.push_back(nullptr);
		execv(kExe.c_str(), argv.data());
		_exit(127);
	}
	return pid;
}

int waitExit(pid_t pid)
{
	int status = 0;
	waitpid(pid, &status, 0);
	return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

AppRun runApp(const std::vector<std::string>& args)
{
	TempDir logs;
	AppRun r;
	r.code = waitExit(spawn(args, logs / "out", logs / "err"));
	r.out = readFile(logs / "out");
	r.err = readFile(logs / "err");
	return r;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b)
{
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

/** args + kFast. */
std::vector<std::string> fast(const std::vector<std::string>& args) { return args + kFast; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string map(const std::string& name) { return rpv_test::mapPath(name); }

/** Expects exit code `code`, `parts` in stderr and no file in out/. */
void expectRejected(const TempDir& d, const std::vector<std::string>& args, int code,
	std::initializer_list<std::string> parts)
{
	std::filesystem::create_directories(d / "out");
	const AppRun r = runApp(args + std::vector<std::string>{"-o", d / "out/x.csv", "-o", d / "out/x.svg"} + kFast);
	EXPECT_EQ(r.code, code) << r.err;
	for (const auto& p : parts) EXPECT_TRUE(has(r.err, p)) << "stderr lacks '" << p << "': " << r.err;
	EXPECT_TRUE(std::filesystem::is_empty(d / "out")) << r.err;
	EXPECT_FALSE(has(r.err, "elapsed_ms")) << r.err;
}
}  // namespace

TEST(RpvConvert, HelpListsFormatsAndFlags)
{
	const AppRun r = runApp({"--help"});
	EXPECT_EQ(r.code, 0);
	for (const char* part : {"INPUTS", ".gridmap.gz", "map_server", "OUTPUTS", ".3Dscene", ".dxf", "--out-dir",
			 "--config", "--dump-config", "--mode", "--seed", "--max-seconds", "--max-generations", "--plot",
			 "--quiet", "--resolution", "--origin", "EXIT CODES", "130"})
		EXPECT_TRUE(has(r.out, part)) << part;
}

TEST(RpvConvert, VersionAndUsageErrors)
{
	const AppRun v = runApp({"--version"});
	EXPECT_EQ(v.code, 0);
	EXPECT_TRUE(has(v.out, "0.")) << v.out;
	const AppRun bad = runApp({"--no-such-flag"});
	EXPECT_EQ(bad.code, 2);
	EXPECT_TRUE(has(bad.err, "--no-such-flag"));
	const AppRun none = runApp({});
	EXPECT_EQ(none.code, 2);
	EXPECT_TRUE(has(none.err, "no input map"));
	const AppRun res = runApp({"--resolution", "abc", map("lse_arena.yaml")});
	EXPECT_EQ(res.code, 2);
}

TEST(RpvConvert, DumpConfigIsACompleteIniOfTheDefaults)
{
	const AppRun r = runApp({"--dump-config"});
	ASSERT_EQ(r.code, 0) << r.err;
	mrpt::config::CConfigFileMemory ini(r.out);
	mrpt_rpv::Options loaded;
	loaded.seed = 12345;  // must be overwritten by the dump
	loaded.loadFromConfigFile(ini, "RPV");
	EXPECT_EQ(mrpt_rpv::io::optionValues(loaded), mrpt_rpv::io::optionValues(mrpt_rpv::Options()));
	std::vector<std::string> keys;
	ini.getAllKeys("RPV", keys);
	EXPECT_EQ(keys.size(), mrpt_rpv::Options::keys().size());
}

TEST(RpvConvert, DumpConfigShowsConfigAndOverrides)
{
	TempDir d;
	writeFile(d / "c.ini", "[RPV]\nseed = 9\nline_penalty = 2.5\n");
	const AppRun r = runApp({"--config", d / "c.ini", "--seed", "11", "--max-seconds", "7", "--dump-config"});
	ASSERT_EQ(r.code, 0) << r.err;
	mrpt::config::CConfigFileMemory ini(r.out);
	mrpt_rpv::Options o;
	o.loadFromConfigFile(ini, "RPV");
	EXPECT_EQ(o.seed, 11u);
	EXPECT_DOUBLE_EQ(o.line_penalty, 2.5);
	EXPECT_DOUBLE_EQ(o.max_seconds, 7.0);
}

TEST(RpvConvert, EveryOutputFormatFromARosMap)
{
	TempDir d;
	std::vector<std::string> args = {map("lse_arena.yaml"), "--plot", d / "o/fit.svg", "--seed", "3"};
	for (const char* ext : {"csv", "geojson", "svg", "png", "dxf", "3Dscene", "json"})
		args = args + std::vector<std::string>{"-o", d / (std::string("o/x.") + ext)};
	const AppRun r = runApp(args + kFast);
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(has(r.err, "elapsed_ms: "));
	const auto csv = mrpt_rpv::io::readSegments(d / "o/x.csv");
	ASSERT_FALSE(csv.segments.empty());
	EXPECT_TRUE(has(csv.meta.at("source"), "lse_arena.yaml"));
	EXPECT_TRUE(has(csv.meta.at("options"), "seed=3"));
	// The GeoJSON holds the wall graph (StructureInEveryVectorOutput), at least one wall per segment's worth.
	EXPECT_FALSE(mrpt_rpv::io::readSegments(d / "o/x.geojson").segments.empty());
	EXPECT_FALSE(rpv_io_test::parseXml(readFile(d / "o/x.svg")).empty());
	EXPECT_FALSE(rpv_io_test::parseXml(readFile(d / "o/fit.svg")).empty());
	EXPECT_EQ(rpv_io_test::dxfGroups(readFile(d / "o/x.dxf")).back().second, "EOF");
	EXPECT_FALSE(cv::imread(d / "o/x.png").empty());
	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(d / "o/x.3Dscene"));
	EXPECT_EQ(scene.getByClass<mrpt::opengl::CSetOfLines>()->size(), csv.segments.size());
	const auto j = nlohmann::json::parse(readFile(d / "o/x.json"));
	EXPECT_EQ(j["options"].size(), mrpt_rpv::Options::keys().size());
	EXPECT_EQ(j["options"]["seed"], 3);
	EXPECT_EQ(j["run"]["n_segments"], csv.segments.size());
	EXPECT_GT(j["quality"]["f1"].get<double>(), 0.5);
	EXPECT_EQ(j["outputs"].size(), 8u);
	// nothing else, no temporary file left
	EXPECT_EQ(d.files(), std::vector<std::string>{"o"});
	EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d / "o"), {}), 8);
}

TEST(RpvConvert, EveryInputFormat)
{
	TempDir d;
	// An MRPT gridmap, plain (written here) and gz (bundled).
	const auto lse = mrpt_rpv::io::loadMap(map("lse_arena.yaml"));
	{
		mrpt::io::CFileOutputStream f(d / "lse.gridmap");
		mrpt::serialization::archiveFrom(f) << lse.grid;
	}
	cv::Mat img = cv::imread(map("lse_arena.pgm"), cv::IMREAD_GRAYSCALE);
	ASSERT_FALSE(img.empty());
	for (const char* f : {"lse.png", "lse.bmp", "lse.jpg", "lse.pgm"}) ASSERT_TRUE(cv::imwrite(d / f, img));
	struct Case
	{
		std::vector<std::string> args;
		std::string name;
	};
	const std::vector<Case> cases = {{{map("uwb_ro_demo.gridmap.gz")}, "gz"}, {{d / "lse.gridmap"}, "plain"},
		{{map("mrpt_map_pgm_32.yaml")}, "yaml"}, {{d / "lse.png", "--resolution", "0.05", "--origin", "-1.5,2.25"}, "png"},
		{{d / "lse.bmp", "--resolution", "0.05"}, "bmp"}, {{d / "lse.jpg", "--resolution", "0.05"}, "jpg"},
		{{d / "lse.pgm", "--resolution", "0.05"}, "pgm"}};
	for (const auto& c : cases)
	{
		const AppRun r = runApp(c.args + std::vector<std::string>{"-o", d / ("out/" + c.name + ".csv")} + kFast);
		EXPECT_EQ(r.code, 0) << c.name << ": " << r.err;
		EXPECT_FALSE(mrpt_rpv::io::readSegments(d / ("out/" + c.name + ".csv")).segments.empty()) << c.name;
	}
	// --origin moves the segments: same map, shifted by (-1.5, 2.25).
	const auto png = mrpt_rpv::io::readSegments(d / "out/png.csv").segments;
	const auto pgm = mrpt_rpv::io::readSegments(d / "out/pgm.csv").segments;
	ASSERT_EQ(png.size(), pgm.size());
	for (size_t i = 0; i < png.size(); i++)
	{
		EXPECT_NEAR(png[i].point1.x - pgm[i].point1.x, -1.5, 1e-6);
		EXPECT_NEAR(png[i].point1.y - pgm[i].point1.y, 2.25, 1e-6);
	}
}

TEST(RpvConvert, BadInputIsRejectedWithExitTwoAndNoOutput)
{
	TempDir d;
	const std::string gz = readFile(map("uwb_ro_demo.gridmap.gz"));
	writeFile(d / "trunc.gridmap.gz", gz.substr(0, gz.size() / 3));
	std::filesystem::copy_file(map("localization_demo.simplemap.gz"), d / "other.gridmap.gz");
	writeFile(d / "empty.yaml", "");
	writeFile(d / "nores.yaml", "image: " + map("lse_arena.pgm") + "\norigin: [0, 0, 0]\n");
	writeFile(d / "noimg.yaml", "image: gone.pgm\nresolution: 0.05\n");
	writeFile(d / "neg.yaml", "image: " + map("lse_arena.pgm") + "\nresolution: -0.05\n");
	writeFile(d / "zero.yaml", "image: " + map("lse_arena.pgm") + "\nresolution: 0\n");
	writeFile(d / "fake.png", "this is text, not a picture\n");
	writeFile(d / "unknown.ini", "[RPV]\nno_such_key = 1\n");
	writeFile(d / "abc.ini", "[RPV]\npopulation_size = abc\n");
	const std::string lse = map("lse_arena.yaml");
	expectRejected(d, {d / "missing.yaml"}, 2, {"missing.yaml", "no such file"});
	expectRejected(d, {d / "empty.yaml"}, 2, {"empty.yaml", "empty file"});
	expectRejected(d, {d / "trunc.gridmap.gz"}, 2, {"trunc.gridmap.gz", "truncated"});
	expectRejected(d, {d / "other.gridmap.gz"}, 2, {"other.gridmap.gz", "CSimpleMap"});
	expectRejected(d, {d / "nores.yaml"}, 2, {"nores.yaml", "'resolution' is missing"});
	expectRejected(d, {d / "noimg.yaml"}, 2, {"noimg.yaml", "gone.pgm", "not found"});
	expectRejected(d, {d / "neg.yaml"}, 2, {"neg.yaml", "resolution must be a finite number > 0"});
	expectRejected(d, {d / "zero.yaml"}, 2, {"zero.yaml", "resolution must be"});
	expectRejected(d, {d / "fake.png", "--resolution", "0.05"}, 2, {"fake.png", "not an image"});
	expectRejected(d, {lse, "-o", d / "out/x.txt"}, 2, {"x.txt", "unknown output extension"});
	expectRejected(d, {lse, "--plot", d / "out/p.gif"}, 2, {"p.gif", "unknown plot extension"});
	expectRejected(d, {"--config", d / "unknown.ini", lse}, 2, {"unknown.ini", "no_such_key", "unknown key"});
	expectRejected(d, {"--config", d / "abc.ini", lse}, 2, {"abc.ini", "population_size", "'abc'"});
	expectRejected(d, {"--config", d / "nope.ini", lse}, 2, {"nope.ini", "no such config file"});
	expectRejected(d, {"--seed", "-1", lse}, 2, {"--seed", "seed"});
	expectRejected(d, {"--mode", "fast", lse}, 2, {"--mode", "fast"});
	expectRejected(d, {map("lse_arena.pgm")}, 2, {"lse_arena.pgm", "--resolution"});
	expectRejected(d, {lse, map("mrpt_map_pgm_32.yaml")}, 2, {"written twice", "{name}"});
	// a bad map among good ones: nothing is written for the good ones either
	expectRejected(d, {lse, d / "neg.yaml", "-o", d / "out/{name}.json"}, 2, {"neg.yaml"});
}

TEST(RpvConvert, UnwritableOutputFolderIsExitOne)
{
	TempDir d;
	writeFile(d / "file", "x");
	const AppRun r = runApp(fast({map("lse_arena.yaml"), "-o", d / "file/x.csv"}));
	EXPECT_EQ(r.code, 1) << r.err;
	EXPECT_TRUE(has(r.err, "file/x.csv")) << r.err;
	EXPECT_TRUE(has(r.err, "cannot create output folder")) << r.err;
	EXPECT_FALSE(has(r.err, "elapsed_ms")) << "checked before the run";
	EXPECT_EQ(d.files(), std::vector<std::string>{"file"});
	if (geteuid() != 0)	 // root writes into any folder
	{
		std::filesystem::create_directory(d / "ro");
		chmod((d / "ro").c_str(), 0555);
		EXPECT_EQ(runApp(fast({map("lse_arena.yaml"), "-o", d / "ro/x.csv"})).code, 1);
	}
}

TEST(RpvConvert, AllUnknownMapSucceedsWithZeroSegments)
{
	TempDir d;
	ASSERT_TRUE(cv::imwrite(d / "u.pgm", cv::Mat(30, 40, CV_8UC1, cv::Scalar(205))));
	writeFile(d / "u.yaml", "image: u.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
							"occupied_thresh: 0.65\nfree_thresh: 0.196\n");
	const AppRun r = runApp(fast({d / "u.yaml", "-o", d / "u.csv", "-o", d / "u.json", "-o", d / "u.svg"}));
	EXPECT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(has(r.err, "all unknown")) << r.err;
	EXPECT_TRUE(has(r.err, "0 segments")) << r.err;
	EXPECT_TRUE(mrpt_rpv::io::readSegments(d / "u.csv").segments.empty());
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "u.json"))["run"]["stop_reason"], "nothing_to_do");
}

TEST(RpvConvert, AllFreeMapSaysItHasNoWalls)
{
	TempDir d;
	ASSERT_TRUE(cv::imwrite(d / "f.png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(254))));
	const AppRun r = runApp(fast({d / "f.png", "--resolution", "0.05", "-o", d / "f.csv"}));
	EXPECT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(has(r.err, "no walls")) << r.err;
	EXPECT_FALSE(has(r.err, "all unknown")) << r.err;
}

TEST(RpvConvert, DoubleDashEndsTheOptionsAndALeadingDashIsUnknown)
{
	TempDir d;
	ASSERT_TRUE(cv::imwrite(d / "-m.png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(254))));
	const std::string cwd = std::filesystem::current_path();
	std::filesystem::current_path(d.path());
	const AppRun bad = runApp(fast({"-m.png", "--resolution", "0.05", "-o", "a.csv"}));
	const AppRun ok = runApp(kFast + std::vector<std::string>{"--resolution", "0.05", "-o", "b.csv", "--", "-m.png"});
	std::filesystem::current_path(cwd);
	EXPECT_EQ(bad.code, 2);
	EXPECT_TRUE(has(bad.err, "-m.png: unknown option")) << bad.err;
	EXPECT_FALSE(has(bad.out, "USAGE")) << bad.out;
	EXPECT_EQ(ok.code, 0) << ok.err;
	EXPECT_TRUE(std::filesystem::exists(d / "b.csv"));
	EXPECT_FALSE(std::filesystem::exists(d / "a.csv"));
}

TEST(RpvConvert, OutputsThatAreInputsOrTwiceTheSameFileAreRefused)
{
	TempDir d;
	ASSERT_TRUE(cv::imwrite(d / "m.png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(254))));
	std::filesystem::create_hard_link(d / "m.png", d / "hard.png");
	const auto before = readFile(d / "m.png");
	const AppRun input = runApp(fast({d / "m.png", "--resolution", "0.05", "-o", d / "./hard.png"}));
	EXPECT_EQ(input.code, 2);
	EXPECT_TRUE(has(input.err, "is the same file as the input")) << input.err;
	const AppRun twice = runApp(fast({d / "m.png", "--resolution", "0.05", "-o", d / "x.svg", "--plot", d / "sub/../x.svg"}));
	EXPECT_EQ(twice.code, 2);
	EXPECT_TRUE(has(twice.err, "two outputs of one run are the same file")) << twice.err;
	EXPECT_EQ(readFile(d / "m.png"), before);
	EXPECT_FALSE(std::filesystem::exists(d / "x.svg"));
}

TEST(RpvConvert, SigintWritesTheBestSoFarAndExits130)
{
	TempDir d;
	writeFile(d / "long.ini", "[RPV]\nmode = paper\nmax_generations = 0\nmax_seconds = 60\nstagnation_generations = 0\n");
	const pid_t pid = spawn({"--config", d / "long.ini", map("raw_exhibition.yaml"), "-o", d / "o/x.csv", "-o",
							 d / "o/x.json", "--plot", d / "o/fit.png"},
		d / "stdout", d / "stderr");
	// The first progress line says the evolution runs.
	const auto t0 = std::chrono::steady_clock::now();
	while (!has(readFile(d / "stderr"), "generation") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	kill(pid, SIGINT);
	const int code = waitExit(pid);
	const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	const std::string err = readFile(d / "stderr");
	EXPECT_EQ(code, 130) << err;
	EXPECT_LT(took, 20.0) << "the run was not stopped";
	EXPECT_TRUE(has(err, "interrupted")) << err;
	EXPECT_TRUE(std::filesystem::is_regular_file(d / "o/x.csv"));
	EXPECT_FALSE(cv::imread(d / "o/fit.png").empty());
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "o/x.json"))["run"]["stop_reason"], "cancelled");
	EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d / "o"), {}), 3);
}

TEST(RpvConvert, SeveralInputsAndAFolderWithOutDir)
{
	TempDir d;
	std::filesystem::create_directory(d / "maps");
	for (const char* f : {"lse_arena.yaml", "lse_arena.pgm", "mrpt_map_pgm_32.yaml", "mrpt_map_pgm_32.pgm"})
		std::filesystem::copy_file(map(f), d / ("maps/" + std::string(f)));
	const AppRun r = runApp(fast({d / "maps", map("uwb_ro_demo.gridmap.gz"), "--out-dir", d / "res", "--formats", "csv,json", "-q"}));
	ASSERT_EQ(r.code, 0) << r.err;
	std::vector<std::string> got;
	for (const auto& e : std::filesystem::directory_iterator(d / "res")) got.push_back(e.path().filename().string());
	std::sort(got.begin(), got.end());
	EXPECT_EQ(got, (std::vector<std::string>{"lse_arena.csv", "lse_arena.json", "mrpt_map_pgm_32.csv",
					   "mrpt_map_pgm_32.json", "uwb_ro_demo.csv", "uwb_ro_demo.json"}));
	size_t elapsed_lines = 0;
	for (size_t p = 0; (p = r.err.find("elapsed_ms: ", p)) != std::string::npos; p++) elapsed_lines++;
	EXPECT_EQ(elapsed_lines, 3u);
	EXPECT_FALSE(has(r.err, "generation")) << "--quiet prints no progress";
}

TEST(RpvConvert, YamlFrameKeepsTheExactOrigin)
{
	TempDir d;
	std::filesystem::copy_file(map("lse_arena.pgm"), d / "m.pgm");
	writeFile(d / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [-3.013, 1.522, 0.0]\n"
							"negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
	const AppRun a = runApp(fast({d / "m.yaml", "-o", d / "mrpt.csv"}));
	const AppRun b = runApp(fast({d / "m.yaml", "-o", d / "yaml.csv", "--frame", "yaml"}));
	ASSERT_EQ(a.code, 0) << a.err;
	ASSERT_EQ(b.code, 0) << b.err;
	EXPECT_TRUE(has(a.err, "not a multiple of the resolution")) << a.err;
	const auto m = mrpt_rpv::io::readSegments(d / "mrpt.csv"), y = mrpt_rpv::io::readSegments(d / "yaml.csv");
	EXPECT_TRUE(has(y.meta.at("frame"), "yaml"));
	ASSERT_EQ(m.segments.size(), y.segments.size());
	ASSERT_FALSE(m.segments.empty());
	for (size_t i = 0; i < m.segments.size(); i++)
	{
		EXPECT_NEAR(y.segments[i].point1.x - m.segments[i].point1.x, -3.013 - (-3.0), 1e-6);
		EXPECT_NEAR(y.segments[i].point2.y - m.segments[i].point2.y, 1.522 - 1.5, 1e-6);
	}
}

// --- the structure stage in the outputs (issue 13) ------------------------------
namespace
{
using nlohmann::json;
using mrpt::math::TSegment2D;

json readJson(const std::string& path) { return json::parse(readFile(path)); }

/** Segments with their end points in order and sorted: the same walls
 * compare equal whatever the order they are written in. */
std::vector<TSegment2D> canonical(std::vector<TSegment2D> segs)
{
	auto key = [](const TSegment2D& s) { return std::tie(s.point1.x, s.point1.y, s.point2.x, s.point2.y); };
	for (auto& s : segs)
		if (std::tie(s.point2.x, s.point2.y) < std::tie(s.point1.x, s.point1.y)) std::swap(s.point1, s.point2);
	std::sort(segs.begin(), segs.end(), [&](const TSegment2D& a, const TSegment2D& b) { return key(a) < key(b); });
	return segs;
}

mrpt::math::TPoint2D pointOf(const json& c) { return {c[0].get<double>(), c[1].get<double>()}; }

/** The wall graph of the report as segments. */
std::vector<TSegment2D> graphWalls(const json& structure)
{
	const json& g = structure["graph"];
	std::vector<TSegment2D> out;
	for (const auto& w : g["walls"]) out.emplace_back(pointOf(g["vertices"][w[0].get<size_t>()]), pointOf(g["vertices"][w[1].get<size_t>()]));
	return out;
}

std::vector<json> featuresOfKind(const json& geo, const std::string& kind)
{
	std::vector<json> out;
	for (const auto& f : geo["features"])
		if (f["properties"].value("kind", "") == kind) out.push_back(f);  // segment features have no kind
	return out;
}

/** GEOS (a real GeoJSON reader) reads the geometry; its validity and area. */
std::pair<bool, double> geosValidArea(const json& geometry)
{
	GEOSContextHandle_t h = GEOS_init_r();
	GEOSGeoJSONReader* r = GEOSGeoJSONReader_create_r(h);
	GEOSGeometry* g = GEOSGeoJSONReader_readGeometry_r(h, r, geometry.dump().c_str());
	double area = -1;
	const bool valid = g && GEOSisValid_r(h, g) == 1 && GEOSArea_r(h, g, &area) == 1;
	if (g) GEOSGeom_destroy_r(h, g);
	GEOSGeoJSONReader_destroy_r(h, r);
	GEOS_finish_r(h);
	return {valid, area};
}

/** The walls of the GeoJSON: every consecutive vertex pair of a "wall" LineString. */
std::vector<TSegment2D> wallSegments(const json& geo)
{
	std::vector<TSegment2D> out;
	for (const auto& f : featuresOfKind(geo, "wall"))
	{
		const auto& c = f["geometry"]["coordinates"];
		for (size_t i = 1; i < c.size(); i++) out.emplace_back(pointOf(c[i - 1]), pointOf(c[i]));
	}
	return out;
}

size_t dxfEntities(const std::vector<std::pair<int, std::string>>& groups, const std::string& type, const std::string& layer)
{
	size_t n = 0;
	for (size_t i = 0; i + 1 < groups.size(); i++)
		n += groups[i].first == 0 && groups[i].second == type && groups[i + 1].first == 8 && groups[i + 1].second == layer;
	return n;
}

void expectRoomsAndDoorsAgree(const json& rooms, const json& doors)
{
	for (const auto& r : rooms)
	{
		const auto [valid, area] = geosValidArea(r["geometry"]);
		EXPECT_TRUE(valid) << "room " << r["properties"]["id"];
		EXPECT_NEAR(area, r["properties"]["area_m2"].get<double>(), 1e-6);
		for (const auto& n : r["properties"]["neighbours"])
		{
			const auto& door_rooms = doors[n["door"].get<size_t>()]["properties"]["rooms"];
			const int me = r["properties"]["id"], other = n["room"];
			EXPECT_TRUE((door_rooms[0] == me && door_rooms[1] == other) || (door_rooms[0] == other && door_rooms[1] == me));
		}
	}
}
}  // namespace

TEST(RpvConvert, StructureInEveryVectorOutput)
{
	TempDir d;
	std::vector<std::string> args = {map("lse_arena.yaml"), "--seed", "3"};
	for (const char* ext : {"csv", "geojson", "svg", "dxf", "json"})
		args = args + std::vector<std::string>{"-o", d / (std::string("x.") + ext)};
	const AppRun r = runApp(args + kFast);
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(has(r.err, "structure: ")) << r.err;
	const json report = readJson(d / "x.json"), s = report["structure"], geo = readJson(d / "x.geojson");
	ASSERT_TRUE(s.is_object());
	// lse_arena: two rooms, one door between them (the map's shape).
	EXPECT_EQ(s["counts"]["rooms"], 2);
	EXPECT_GE(s["counts"]["doors"].get<int>(), 1);
	EXPECT_GE(s["graph_quality"]["f1"].get<double>(), report["quality"]["f1"].get<double>() - 1e-9);
	EXPECT_LE(s["graph_quality"]["free_violation"].get<double>(), report["quality"]["free_violation"].get<double>() + 1e-9);
	// GeoJSON walls are the graph's edges, on its exact vertex coordinates.
	EXPECT_EQ(canonical(wallSegments(geo)).size(), graphWalls(s).size());
	const auto a = canonical(wallSegments(geo)), b = canonical(graphWalls(s));
	for (size_t i = 0; i < a.size() && i < b.size(); i++)
		EXPECT_TRUE(a[i].point1 == b[i].point1 && a[i].point2 == b[i].point2) << "wall " << i;
	// Our reader takes the walls, not the doors, rooms or free space.
	EXPECT_EQ(mrpt_rpv::io::readSegments(d / "x.geojson").segments.size(), b.size());
	// Rooms and free space: valid polygons for GEOS, areas as stated, neighbours through their doors.
	const auto rooms = featuresOfKind(geo, "room"), doors = featuresOfKind(geo, "door"), free = featuresOfKind(geo, "free_space");
	EXPECT_EQ(rooms.size(), s["counts"]["rooms"].get<size_t>());
	EXPECT_EQ(doors.size(), s["counts"]["doors"].get<size_t>());
	ASSERT_FALSE(free.empty());
	for (const auto& f : free) EXPECT_TRUE(geosValidArea(f["geometry"]).first);
	expectRoomsAndDoorsAgree(json(rooms), json(doors));
	// DXF layers; SVG rooms by id; the CSV stays the segments.
	const auto groups = rpv_io_test::dxfGroups(readFile(d / "x.dxf"));
	EXPECT_EQ(dxfEntities(groups, "LINE", "WALLS"), b.size());
	EXPECT_EQ(dxfEntities(groups, "LINE", "DOORS"), doors.size());
	EXPECT_GE(dxfEntities(groups, "POLYLINE", "ROOMS"), rooms.size());
	EXPECT_EQ(dxfEntities(groups, "TEXT", "ROOM_LABELS"), rooms.size());
	EXPECT_TRUE(has(readFile(d / "x.svg"), "id=\"room1\""));
	EXPECT_EQ(mrpt_rpv::io::readSegments(d / "x.csv").segments.size(), report["run"]["n_segments"].get<size_t>());
}

TEST(RpvConvert, NoStructureWritesTheSegmentsOnly)
{
	TempDir d;
	const AppRun r = runApp(fast({map("lse_arena.yaml"), "--no-structure", "-o", d / "x.csv", "-o", d / "x.geojson", "-o", d / "x.json"}));
	ASSERT_EQ(r.code, 0) << r.err;
	rpv_io_test::expectSameSegments(mrpt_rpv::io::readSegments(d / "x.csv").segments,
		mrpt_rpv::io::readSegments(d / "x.geojson").segments, 1e-9);
	EXPECT_FALSE(readJson(d / "x.json").contains("structure"));
	EXPECT_TRUE(featuresOfKind(readJson(d / "x.geojson"), "room").empty());
}

TEST(RpvConvert, FilesOfOtherToolsWithTheirOptions)
{
	TempDir d;
	writeFile(d / "e.ini", "[EXPORT]\nwall_height = 3.25\nnav2_kinds = walls\nlevel_name = ground\n");
	const AppRun r = runApp(fast({map("lse_arena.yaml"), "--config", d / "e.ini", "-o", d / "w.world", "-o",
		d / "b.building.yaml", "-o", d / "z.nav2.yaml", "-o", d / "r.route.geojson", "-o", d / "x.json"}));
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(has(readFile(d / "w.world"), "<sdf version=\"1.6\">"));
	EXPECT_TRUE(has(readFile(d / "w.world"), " 3.25</size>"));
	EXPECT_TRUE(has(readFile(d / "b.building.yaml"), "\n  ground:\n"));
	EXPECT_FALSE(has(readFile(d / "z.nav2.yaml"), "room_1:"));
	EXPECT_TRUE(has(readFile(d / "z.nav2.yaml"), "wall_1:"));
	const auto route = nlohmann::json::parse(readFile(d / "r.route.geojson"));
	EXPECT_FALSE(route["features"].empty());
	EXPECT_EQ(readJson(d / "x.json")["export_options"]["wall_height"], 3.25);
	for (const char* f : {"w.world", "b.building.yaml", "z.nav2.yaml", "r.route.geojson"})
		EXPECT_TRUE(has(r.err, std::string("wrote ") + (d / f))) << f << ": " << r.err;
	// --out-dir writes them by extension too.
	const AppRun dir = runApp(fast({map("lse_arena.yaml"), "--out-dir", d / "all", "--formats",
		"sdf,building.yaml,nav2.yaml,route.geojson", "-q"}));
	ASSERT_EQ(dir.code, 0) << dir.err;
	for (const char* f : {"lse_arena.sdf", "lse_arena.building.yaml", "lse_arena.nav2.yaml", "lse_arena.route.geojson"})
		EXPECT_TRUE(std::filesystem::is_regular_file(d / (std::string("all/") + f))) << f;
	// Bad [EXPORT] values and a route graph without the structure: exit 2, nothing written.
	writeFile(d / "bad.ini", "[EXPORT]\nwall_colour = grey\n");
	expectRejected(d, {map("lse_arena.yaml"), "--config", d / "bad.ini"}, 2, {"bad.ini", "wall_colour"});
	expectRejected(d, {map("lse_arena.yaml"), "--no-structure", "-o", d / "out/r.route.geojson"}, 2,
		{"r.route.geojson", "structure"});
}

TEST(RpvConvert, StructureOptionsComeFromTheConfig)
{
	TempDir d;
	// --dump-config has [STRUCTURE]; a changed key reaches the report.
	const AppRun dump = runApp({"--dump-config"});
	ASSERT_EQ(dump.code, 0);
	EXPECT_TRUE(has(dump.out, "[STRUCTURE]")) << dump.out;
	writeFile(d / "s.ini", "[STRUCTURE]\ndoor_max_width = 1.5\n");
	const AppRun r = runApp(fast({map("lse_arena.yaml"), "--config", d / "s.ini", "-o", d / "x.json"}));
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(readJson(d / "x.json")["structure_options"]["door_max_width"], 1.5);
	// Bad values and unknown keys: exit 2 naming the key, nothing written.
	writeFile(d / "bad.ini", "[STRUCTURE]\ndoor_min_width = 3\n");
	expectRejected(d, {map("lse_arena.yaml"), "--config", d / "bad.ini"}, 2, {"door_m"});
	writeFile(d / "unknown.ini", "[STRUCTURE]\ndoor_wdith = 1\n");
	expectRejected(d, {map("lse_arena.yaml"), "--config", d / "unknown.ini"}, 2, {"door_wdith"});
}
