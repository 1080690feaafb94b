// Faults during a run of rpv-convert, rpv-slam-post and rpv-merge (issue 7):
// a full disk (RLIMIT_FSIZE: writes fail with EFBIG), an output folder that
// vanishes, SIGINT / SIGTERM during a long run, kill -9 during writing. After
// each, every output is absent, the previous complete version, or complete;
// only hidden temporary files may remain (after kill -9). SIGINT of
// rpv-convert with CSV, JSON and a PNG plot is tested in tests/apps.
#include <mrpt_rpv/io/segments_io.h>

#include <random>
#include <thread>

#include "fault_util.h"
#include "test_util.h"

using namespace rpv_fault_test;
using rpv_io_test::TempDir;
using rpv_io_test::writeFile;

namespace
{
const std::string kConvert = RPV_CONVERT_EXE, kSlamPost = RPV_SLAM_POST_EXE, kMerge = RPV_MERGE_EXE;

std::string map(const std::string& name) { return rpv_test::mapPath(name); }

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b)
{
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

/** Every output format of rpv-convert, and the two plot formats (one plot a
 * run). */
const std::vector<std::string> kConvertOutputs = {"x.csv", "x.geojson", "x.svg", "x.png", "x.dxf", "x.3Dscene", "x.json",
	"x.sdf", "x.building.yaml", "x.nav2.yaml", "x.route.geojson"};
const std::vector<std::string> kPlots = {"fit.svg", "fit.png"};
const std::vector<std::string> kAllConvertOutputs = {"x.csv", "x.geojson", "x.svg", "x.png", "x.dxf", "x.3Dscene",
	"x.json", "x.sdf", "x.building.yaml", "x.nav2.yaml", "x.route.geojson", "fit.png"};

/** -o DIR/NAME (--plot for fit.*) for every name. */
std::vector<std::string> outputArgs(const std::string& dir, const std::vector<std::string>& names)
{
	std::vector<std::string> a;
	for (const auto& n : names)
		a = a + std::vector<std::string>{n.rfind("fit.", 0) == 0 ? "--plot" : "-o", dir + "/" + n};
	return a;
}

/** A short rpv-convert run of a small map writing `names` into `dir`. */
std::vector<std::string> convertArgs(const std::string& dir, const std::vector<std::string>& names)
{
	return std::vector<std::string>{map("lse_arena.yaml"), "--seed", "4", "--max-generations", "150", "-q"} +
		   outputArgs(dir, names);
}

/** A run that lasts until it is interrupted (paper mode, 60 s limit). */
std::string longRunIni(const TempDir& d, const std::string& mode = "paper")
{
	writeFile(d / "long.ini", "[RPV]\nmode = " + mode +
								  "\nmax_generations = 0\nmax_seconds = 60\nstagnation_generations = 0\n"
								  "tile_generations = 100000000\ntile_stagnation = 0\n");
	return d / "long.ini";
}

/** Writes previousVersion() under every name in `dir`. */
void writePrevious(const std::string& dir, const std::vector<std::string>& names)
{
	fs::create_directories(dir);
	for (const auto& n : names) writeFile(dir + "/" + n, previousVersion(n));
}

/** A write failure as the apps report it: the file and why. */
void expectWriteFailure(const Exit& e, const std::string& out, const std::string& what)
{
	EXPECT_FALSE(e.signalled) << what << ": " << e.describe() << "\n" << out;
	EXPECT_EQ(e.code, 1) << what << "\n" << out;
	EXPECT_TRUE(has(out, "write failed") || has(out, "File too large") || has(out, "cannot write"))
		<< what << ": no clear message: " << out;
}

/** After a run that failed in `dir`: every output the previous version or
 * complete, no other file (no temporary). */
void expectPreviousOrComplete(const std::string& dir, const std::string& ref_dir, const std::vector<std::string>& names,
	const std::string& what)
{
	for (const auto& n : names)
	{
		ASSERT_TRUE(fs::exists(dir + "/" + n)) << what << ": " << n << " is gone";
		expectAbsentPreviousOrComplete(dir + "/" + n, previousVersion(n), ref_dir + "/" + n, what);
	}
	EXPECT_EQ(strayFiles(dir, names, false), std::vector<std::string>{}) << what;
}

/** Limits that make writing `name` (`size` bytes in the reference run)
 * fail near its end: only the last buffer fails, when the file is closed
 * (what library writers miss); for the writers of other libraries (PNG,
 * gzip) also in the middle. Reports only in the middle: their times make
 * their size vary from run to run. */
std::vector<long long> limitsFor(const std::string& name, uintmax_t size)
{
	const auto s = static_cast<long long>(size);
	if (endsWith(name, ".json")) return {s / 2};
	if (endsWith(name, ".png") || endsWith(name, ".3Dscene")) return {s / 2, s - std::min<long long>(64, s / 4)};
	return {s - std::min<long long>(64, s / 4)};
}

/** File size limits for a run writing `names` (in this order) into `ref`:
 * 1 byte (the first write fails), and each file's size - 1 where that file
 * is the first to fail (all before it are smaller): it then fails only when
 * it is closed. */
std::set<long long> closeTimeLimits(const std::string& ref, const std::vector<std::string>& names)
{
	std::set<long long> limits = {1};
	uintmax_t largest_before = 0;
	for (const auto& n : names)
	{
		const uintmax_t size = fs::file_size(ref + "/" + n);
		if (size > largest_before + 1) limits.insert(static_cast<long long>(size) - 1);
		largest_before = std::max(largest_before, size);
	}
	return limits;
}
}  // namespace

// --- the output folder fills up ----------------------------------------------

TEST(DiskFull, RpvConvertEachFormatFailsWithExitOneAndKeepsThePreviousFile)
{
	TempDir d;
	const std::string ref = d / "ref";
	ASSERT_EQ(run(kConvert, convertArgs(ref, kAllConvertOutputs)).code, 0);
	ASSERT_EQ(run(kConvert, convertArgs(ref, {"fit.svg"})).code, 0);
	for (const auto& name : kConvertOutputs + kPlots)
		for (long long limit : limitsFor(name, fs::file_size(ref + "/" + name)))
		{
			const std::string dir = d / ("full-" + std::to_string(limit));
			writePrevious(dir, {name});
			std::string out;
			const Exit e = run(kConvert, convertArgs(dir, {name}), &out, limit);
			const std::string what = name + " with a file size limit of " + std::to_string(limit);
			expectWriteFailure(e, out, what);
			EXPECT_TRUE(has(out, name)) << what << ": the message does not name the file: " << out;
			EXPECT_EQ(readFile(dir + "/" + name), previousVersion(name)) << what << ": the previous file is lost";
			EXPECT_EQ(strayFiles(dir, {name}, false), std::vector<std::string>{}) << what;
			fs::remove_all(dir);
		}
}

TEST(DiskFull, RpvConvertAllFormatsAtOnce)
{
	TempDir d;
	const std::string ref = d / "ref", dir = d / "full";
	const auto& all = kAllConvertOutputs;
	ASSERT_EQ(run(kConvert, convertArgs(ref, all)).code, 0);
	// 5 KB: the small outputs fit, the PNG picture (11 KB) does not.
	writePrevious(dir, all);
	std::string out;
	expectWriteFailure(run(kConvert, convertArgs(dir, all), &out, 5000), out, "5 KB");
	expectPreviousOrComplete(dir, ref, all, "5 KB");
	ASSERT_GT(fs::file_size(ref + "/x.png"), 5000u);
	EXPECT_EQ(readFile(dir + "/x.png"), previousVersion("x.png")) << "the PNG cannot have been written";
	EXPECT_NE(readFile(dir + "/x.csv"), previousVersion("x.csv")) << "the CSV (first, small) was not written";
	// Nothing fits: the first output fails, nothing else is touched.
	writePrevious(dir, all);
	expectWriteFailure(run(kConvert, convertArgs(dir, all), &out, 1), out, "1 byte");
	for (const auto& n : all) EXPECT_EQ(readFile(dir + "/" + n), previousVersion(n)) << n;
	EXPECT_EQ(strayFiles(dir, all, false), std::vector<std::string>{});
}

TEST(DiskFull, AFailedFlushToDiskIsExitOneAndKeepsThePreviousFile)
{
	// fsync() fails (EIO: the data could not be written back, e.g. a failing
	// or full network volume): the output must not replace the previous one.
	TempDir d;
	writePrevious(d / "o", {"x.csv", "x.json"});
	std::string out;
	const Exit e = run(kConvert, convertArgs(d / "o", {"x.csv", "x.json"}), &out, -1, RPV_FSYNC_EIO);
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 1) << out;
	EXPECT_TRUE(has(out, "x.csv: cannot flush to disk")) << out;
	for (const auto& n : {"x.csv", "x.json"}) EXPECT_EQ(readFile(d / ("o/" + std::string(n))), previousVersion(n)) << n;
	EXPECT_EQ(strayFiles(d / "o", {"x.csv", "x.json"}, false), std::vector<std::string>{});
}

namespace
{
/** rpv-slam-post's outputs for an input named "m" (see its README). */
const std::vector<std::string> kSlamOutputs = {"m.gridmap.gz", "m.pgm", "m.yaml", "m.csv", "m.geojson", "m.svg",
	"m_path.csv", "m.png", "m.json"};

/** A coarse grid (1 m) of the bundled malaga simplemap; no time limit, so
 * that every run gives the same result. Its SVG (with the keyframe path) is
 * larger than every output written before it. */
std::vector<std::string> slamArgs(const TempDir& d, const std::string& out_dir)
{
	if (!fs::exists(d / "m.simplemap.gz"))
	{
		fs::copy_file(map("malaga_cs_fac.simplemap.gz"), d / "m.simplemap.gz");
		writeFile(d / "slam.ini", "[GRID]\nresolution = 1.0\n[RPV]\nmax_seconds = 0\nline_cost = 3\n");
	}
	return {d / "m.simplemap.gz", "-o", out_dir, "--config", d / "slam.ini", "-q"};
}
}  // namespace

TEST(DiskFull, RpvSlamPostEachOutputFailsCleanly)
{
	TempDir d;
	const std::string ref = d / "ref";
	std::string out;
	ASSERT_EQ(run(kSlamPost, slamArgs(d, ref), &out).code, 0) << out;
	const auto limits = closeTimeLimits(ref, kSlamOutputs);
	EXPECT_GE(limits.size(), 4u) << "the SVG must be the first to fail at one of the limits";
	for (long long limit : limits)
	{
		const std::string dir = d / "full", what = "file size limit " + std::to_string(limit);
		writePrevious(dir, kSlamOutputs);
		expectWriteFailure(run(kSlamPost, slamArgs(d, dir), &out, limit), out, what);
		expectPreviousOrComplete(dir, ref, kSlamOutputs, what);
		fs::remove_all(dir);
	}
}

namespace
{
const std::vector<std::string> kMergeOutputs = {"m.csv", "m.geojson", "m.svg", "p.png", "r.json"};

/** rpv-merge of a vector map with itself, every output into `dir`. */
std::vector<std::string> mergeArgs(const TempDir& d, const std::string& dir)
{
	if (!fs::exists(d / "a.csv"))
	{
		EXPECT_EQ(run(kConvert, {map("localization_demo.gridmap.gz"), "-o", d / "a.csv", "-q"}).code, 0);
	}
	return {d / "a.csv", d / "a.csv", "-o", dir + "/m.csv", "-o", dir + "/m.geojson", "-o", dir + "/m.svg",
		"--picture", dir + "/p.png", "--report", dir + "/r.json", "-q"};
}
}  // namespace

TEST(DiskFull, RpvMergeEachOutputFailsCleanly)
{
	TempDir d;
	const std::string ref = d / "ref";
	std::string out;
	ASSERT_EQ(run(kMerge, mergeArgs(d, ref), &out).code, 0) << out;
	for (long long limit : closeTimeLimits(ref, kMergeOutputs))
	{
		const std::string dir = d / "full", what = "file size limit " + std::to_string(limit);
		writePrevious(dir, kMergeOutputs);
		expectWriteFailure(run(kMerge, mergeArgs(d, dir), &out, limit), out, what);
		expectPreviousOrComplete(dir, ref, kMergeOutputs, what);
		fs::remove_all(dir);
	}
}

// --- the output folder vanishes ----------------------------------------------

TEST(FolderVanishes, RemovedDuringTheRunIsCreatedAgainForTheBestResult)
{
	TempDir d;
	const std::string ini = longRunIni(d);
	Child c(kConvert, {"--config", ini, map("raw_exhibition.yaml"), "-o", d / "o/x.csv", "-o", d / "o/x.json"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	ASSERT_TRUE(fs::is_empty(d / "o"));
	fs::remove_all(d / "o");
	c.signal(SIGINT);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 130) << c.output();
	EXPECT_FALSE(mrpt_rpv::io::readSegments(d / "o/x.csv").segments.empty());
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "o/x.json"))["run"]["stop_reason"], "cancelled");
	EXPECT_EQ(strayFiles(d / "o", {"x.csv", "x.json"}, false), std::vector<std::string>{});
}

TEST(FolderVanishes, ReplacedByAFileIsExitOneWithAClearMessage)
{
	TempDir d;
	const std::string ini = longRunIni(d);
	Child c(kConvert, {"--config", ini, map("raw_exhibition.yaml"), "-o", d / "o/x.csv", "-o", d / "o/x.svg"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	fs::remove_all(d / "o");
	writeFile(d / "o", "not a folder");
	c.signal(SIGTERM);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 1) << c.output();
	EXPECT_TRUE(has(c.output(), "o/x.csv")) << c.output();
	EXPECT_TRUE(has(c.output(), "cannot create output folder")) << c.output();
	EXPECT_EQ(readFile(d / "o"), "not a folder");
}

namespace
{
/** Outputs of a big map (localization_demo, 930k cells) after a short
 * evolution: writing them takes a while. */
const std::vector<std::string> kBigOutputs = {"x.csv", "x.geojson", "x.svg", "x.json", "x.png", "x.3Dscene"};
std::vector<std::string> bigArgs(const std::string& dir)
{
	return std::vector<std::string>{map("localization_demo.gridmap.gz"), "--mode", "paper", "--max-generations", "1",
			   "-q"} +
		   outputArgs(dir, kBigOutputs);
}

/** Waits until `dir` holds `name` and a hidden temporary file (an output
 * being written after it); false if the child ended first. */
bool waitForTempAfter(Child& c, const std::string& dir, const std::string& name)
{
	while (kill(c.pid(), 0) == 0 && c.seconds() < 60)
	{
		std::error_code ec;
		if (fs::exists(dir + "/" + name, ec))
			for (const auto& e : fs::directory_iterator(dir, ec))
				if (isHiddenTemp(e.path().filename().string())) return true;
		std::this_thread::yield();
	}
	return false;
}
}  // namespace

TEST(FolderVanishes, RemovedWhileAnOutputIsWritten)
{
	// The folder goes while a temporary file is being written (after the
	// first output): the rename (or the next file) fails, exit 1 naming the
	// output; never a crash, never a partial file.
	TempDir d;
	ASSERT_EQ(run(kConvert, bigArgs(d / "ref")).code, 0);
	int hit = 0;
	for (int attempt = 0; attempt < 4 && hit == 0; attempt++)
	{
		const std::string dir = d / ("run" + std::to_string(attempt));
		Child c(kConvert, bigArgs(dir));
		if (!waitForTempAfter(c, dir, "x.csv")) continue;  // too late: try again
		for (int k = 0; k < 50 && fs::exists(dir); k++)
		{
			std::error_code ec;
			fs::remove_all(dir, ec);  // may race with a file being created
		}
		const Exit e = c.wait();
		EXPECT_FALSE(e.signalled) << e.describe() << "\n" << c.output();
		EXPECT_TRUE(e.code == 0 || e.code == 1) << e.describe() << "\n" << c.output();
		if (e.code != 1) continue;	// done before the folder went
		hit++;
		EXPECT_TRUE(has(c.output(), dir + "/x.")) << "the message names no output: " << c.output();
		EXPECT_TRUE(has(c.output(), "cannot")) << c.output();
		std::cerr << "folder removed mid-write: " << c.output();
		if (fs::exists(dir))
			for (const auto& n : kBigOutputs)
				expectAbsentPreviousOrComplete(dir + "/" + n, "", d / ("ref/" + n), "folder removed mid-write");
	}
	EXPECT_EQ(hit, 1) << "no attempt removed the folder while an output was written";
}

// --- signals during a long run -----------------------------------------------

TEST(Signals, SigtermWritesEveryFormatCompleteAndExits143)
{
	TempDir d;
	Child c(kConvert, std::vector<std::string>{"--config", longRunIni(d), map("raw_exhibition.yaml")} +
						  outputArgs(d / "o", kAllConvertOutputs));
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	c.signal(SIGTERM);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 143) << c.output();
	EXPECT_LT(c.seconds(), 30.0) << "the run was not stopped";
	EXPECT_TRUE(has(c.output(), "interrupted (SIGTERM)")) << c.output();
	const auto j = nlohmann::json::parse(readFile(d / "o/x.json"));
	EXPECT_EQ(j["run"]["stop_reason"], "cancelled");
	const auto csv = mrpt_rpv::io::readSegments(d / "o/x.csv");
	EXPECT_TRUE(has(csv.meta.at("result"), "cancelled"));
	EXPECT_EQ(j["run"]["n_segments"], csv.segments.size());
	rpv_io_test::expectSameSegments(csv.segments, mrpt_rpv::io::readSegments(d / "o/x.geojson").segments);
	EXPECT_TRUE(endsWith(readFile(d / "o/x.svg"), "</svg>\n"));
	EXPECT_FALSE(cv::imread(d / "o/x.png").empty());
	EXPECT_FALSE(cv::imread(d / "o/fit.png").empty());
	EXPECT_EQ(rpv_io_test::dxfGroups(readFile(d / "o/x.dxf")).back().second, "EOF");
	mrpt::opengl::COpenGLScene scene;
	EXPECT_TRUE(scene.loadFromFile(d / "o/x.3Dscene"));
	EXPECT_EQ(strayFiles(d / "o", kAllConvertOutputs, false), std::vector<std::string>{});
}

TEST(Signals, SigintWithSeveralMapsWritesTheInterruptedOneAndSkipsTheRest)
{
	TempDir d;
	Child c(kConvert, {"--config", longRunIni(d), map("raw_exhibition.yaml"), map("lse_arena.yaml"), "-o",
						  d / "o/{name}.csv", "-o", d / "o/{name}.json"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	c.signal(SIGINT);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 130) << c.output();
	EXPECT_TRUE(has(c.output(), "interrupted (SIGINT): outputs written for 1 of 2 maps")) << c.output();
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "o/raw_exhibition.json"))["run"]["stop_reason"], "cancelled");
	EXPECT_FALSE(mrpt_rpv::io::readSegments(d / "o/raw_exhibition.csv").segments.empty());
	EXPECT_EQ(strayFiles(d / "o", {"raw_exhibition.csv", "raw_exhibition.json"}, false), std::vector<std::string>{})
		<< "the second map was processed";
}

TEST(Signals, SigintStopsTheEnhancedModesTiles)
{
	TempDir d;
	Child c(kConvert, {"--config", longRunIni(d, "enhanced"), map("raw_exhibition.yaml"), "-o", d / "o/x.csv", "-o",
						  d / "o/x.json"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	c.signal(SIGINT);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 130) << c.output();
	EXPECT_LT(c.seconds(), 30.0) << "the run was not stopped";
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "o/x.json"))["run"]["stop_reason"], "cancelled");
	EXPECT_FALSE(mrpt_rpv::io::readSegments(d / "o/x.csv").segments.empty()) << "the best so far has walls";
}

TEST(Signals, ASecondSignalEndsAtOnceLeavingNoPartialFile)
{
	TempDir d;
	writePrevious(d / "o", {"x.csv", "x.svg"});
	Child c(kConvert, {"--config", longRunIni(d), map("raw_exhibition.yaml"), "-o", d / "o/x.csv", "-o", d / "o/x.svg"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	c.signal(SIGINT);
	c.signal(SIGINT);
	const Exit e = c.wait();
	// Killed by the second SIGINT, or done writing before it came.
	EXPECT_TRUE((e.signalled && e.code == SIGINT) || (!e.signalled && e.code == 130)) << e.describe();
	for (const auto& n : {"x.csv", "x.svg"})
	{
		const std::string text = readFile(d / ("o/" + std::string(n)));
		if (text == previousVersion(n)) continue;
		if (endsWith(n, ".svg"))
			EXPECT_TRUE(endsWith(text, "</svg>\n")) << "cut short";
		else
			EXPECT_NO_THROW(mrpt_rpv::io::readSegments(d / ("o/" + std::string(n))));
	}
	EXPECT_EQ(strayFiles(d / "o", {"x.csv", "x.svg"}, true), std::vector<std::string>{});
}

TEST(Signals, RpvSlamPostSavesTheBestResultOnSigint)
{
	TempDir d;
	fs::copy_file(map("malaga_cs_fac.simplemap.gz"), d / "m.simplemap.gz");
	writeFile(d / "long.ini", "[RPV]\nmode = paper\nmax_generations = 0\nmax_seconds = 60\nstagnation_generations = 0\n");
	Child c(kSlamPost, {d / "m.simplemap.gz", "-o", d / "o", "--config", d / "long.ini"});
	ASSERT_TRUE(c.waitFor("generation", 30)) << c.output();
	std::this_thread::sleep_for(std::chrono::milliseconds(300));
	c.signal(SIGINT);
	const Exit e = c.wait();
	EXPECT_FALSE(e.signalled) << e.describe();
	EXPECT_EQ(e.code, 130) << c.output();
	EXPECT_TRUE(has(c.output(), "interrupted")) << c.output();
	for (const auto& n : kSlamOutputs) EXPECT_TRUE(fs::exists(d / ("o/" + n))) << n;
	EXPECT_EQ(nlohmann::json::parse(readFile(d / "o/m.json"))["run"]["stop_reason"], "cancelled");
	EXPECT_FALSE(mrpt_rpv::io::readSegments(d / "o/m.csv").segments.empty());
}

// --- kill -9 during writing ------------------------------------------------------

namespace
{
/** Runs `exe` with `args(dir)` `runs` times, killed (SIGKILL) at random
 * moments of its writing phase: from the moment its first output (`first`)
 * has been renamed into place, within the time an undisturbed run takes from
 * there to its end. Half of the runs replace previous versions of the
 * `names`. Every output must be absent, previous or complete; only hidden
 * temporary files may remain. */
void killDuringWriting(const std::string& exe, const std::function<std::vector<std::string>(const std::string&)>& args,
	const std::vector<std::string>& names, const std::string& first, int runs, unsigned seed)
{
	TempDir d;
	double first_output = 0, total = 0;
	{
		Child calib(exe, args(d / "ref"));
		while (!fs::exists(d / ("ref/" + first)) && kill(calib.pid(), 0) == 0) std::this_thread::yield();
		first_output = calib.seconds();
		ASSERT_EQ(calib.wait().code, 0) << calib.output();
		total = calib.seconds();
	}
	std::mt19937 rng(seed);
	int complete = 0, previous = 0, absent = 0, temps = 0;
	for (int i = 0; i < runs; i++)
	{
		const std::string dir = d / ("run" + std::to_string(i)), prev = i % 2 ? "previous" : "";
		fs::create_directories(dir);
		if (i % 2)
			for (const auto& n : names) writeFile(dir + "/" + n, previousVersion(n));
		const double window = total - first_output;
		const double delay = i + 1 == runs ? window : std::uniform_real_distribution<double>(0, window)(rng);
		{
			Child c(exe, args(dir));
			// Anchored on the run's own progress: its first output in place.
			const std::string f = dir + "/" + first;
			const uintmax_t old_size = prev.empty() ? uintmax_t(-1) : previousVersion(first).size();
			std::error_code ec;
			while (kill(c.pid(), 0) == 0 && c.seconds() < 60 &&
				   !(fs::exists(f, ec) && fs::file_size(f, ec) != old_size && !ec))
				std::this_thread::yield();
			std::this_thread::sleep_for(std::chrono::duration<double>(delay));
			c.signal(SIGKILL);
			c.wait();
		}
		const std::string what = "killed " + std::to_string(delay) + " s after " + first + " was written";
		for (const auto& n : names)
		{
			const std::string p = dir + "/" + n;
			if (!fs::exists(p)) absent++;
			else if (readFile(p) == previousVersion(n)) previous++;
			else complete++;
			expectAbsentPreviousOrComplete(p, prev.empty() ? "" : previousVersion(n), d / ("ref/" + n), what);
			if (!prev.empty())
			{
				EXPECT_TRUE(fs::exists(p)) << what << ": " << n << ": the previous version is lost";
			}
		}
		EXPECT_EQ(strayFiles(dir, names, true), std::vector<std::string>{}) << what;
		temps += int(strayFiles(dir, names, false).size());
		fs::remove_all(dir);
	}
	std::cerr << runs << " runs killed within " << total - first_output << " s after " << first << ": outputs complete "
			  << complete << ", previous " << previous << ", absent " << absent << "; hidden temporary files left "
			  << temps << "\n";
	EXPECT_GT(complete, 0) << "no kill came late enough to see a complete output";
}
}  // namespace

TEST(Kill9, RpvConvertOutputsAreAbsentPreviousOrComplete)
{
	// A big map (930k cells) with large outputs.
	killDuringWriting(kConvert, bigArgs, kBigOutputs, "x.csv", 6, 9);
}

TEST(Kill9, RpvSlamPostOutputsAreAbsentPreviousOrComplete)
{
	// Its own writers: the gridmap, the PGM, the SVG and the report rewritten
	// inside their temporary files.
	TempDir d;
	slamArgs(d, d / "unused");
	killDuringWriting(kSlamPost, [&](const std::string& dir) { return slamArgs(d, dir); }, kSlamOutputs,
		"m.gridmap.gz", 3, 11);
}
