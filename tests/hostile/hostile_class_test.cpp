// Issue 12, class by class: what the 19 cases stand for, over every app and
// format (outputs over inputs, non-regular files, "--", numeric flags,
// duplicated keys, damaged MRPT files, file names, cancellation, grid
// sizes, empty and truncated files, gzip bombs, vector files that lie,
// merging a map with itself).
#include <signal.h>
#include <unistd.h>

#include <mrpt/poses/CPose3D.h>

#include <cmath>

#include "hostile_fixture.h"

using namespace hostile;
using nlohmann::json;

namespace
{
class HostileClass : public Hostile
{
   protected:
	/** tmp/sub/name as the office image (plain image maps need --resolution). */
	std::string png(const std::string& sub, const std::string& name = "m.png") const
	{
		return officePng(sub + "/" + name);
	}
	std::string link(const std::string& target, const std::string& name) const
	{
		const std::string p = tmp / name;
		fs::create_directories(fs::path(p).parent_path());
		fs::create_symlink(target, p);
		return p;
	}
};

/** The input each output-over-input case must leave alone. */
struct Guarded
{
	Case c;
	std::string input;
};
}  // namespace

// D10, D11 in every app: an output that is an input (the same path, spelled
// otherwise, through a symlink or a hard link, or the image a YAML names) is
// refused with exit 2, and the input is untouched.
TEST_F(HostileClass, C01_NoOutputOverwritesAnInput)
{
	const std::string sm = officeSimplemap();
	std::vector<Guarded> g;
	auto add = [&](Launch r, const std::string& out, const std::string& input) { g.push_back({{r, out, kIsInput}, input}); };
	const std::string m1 = png("1");
	add(with(App::Convert, {m1, "--resolution", "0.05", "-o", m1, "-q"}), m1, m1);
	const std::string m2 = png("2");
	add(with(App::Convert, {m2, "--resolution", "0.05", "-o", tmp / "2/x.csv", "--plot", m2, "-q"}), m2, m2);
	const std::string y3 = officeYaml("3/x.yaml", "x.png");
	add(with(App::Convert, {y3, "-o", tmp / "3/x.png", "-q"}), tmp / "3/x.png", tmp / "3/x.png");
	officeYaml("14/x.yaml", "x.png");  // a folder of maps written into itself
	add(with(App::Convert, {tmp / "14", "--out-dir", tmp / "14", "--formats", "png", "-q"}), "x.png", tmp / "14/x.png");
	const std::string m4 = png("4"), o4 = tmp / "4/../4/./m.png";
	add(with(App::Convert, {m4, "--resolution", "0.05", "-o", o4, "-q"}), o4, m4);
	const std::string m5 = png("5"), o5 = link(tmp / "5", "5-alias") + "/m.png";
	add(with(App::Convert, {m5, "--resolution", "0.05", "-o", o5, "-q"}), o5, m5);
	const std::string m6 = png("6"), o6 = link(m6, "6/alias.png");
	add(with(App::Convert, {m6, "--resolution", "0.05", "-o", o6, "-q"}), o6, m6);
	const std::string m7 = png("7"), o7 = tmp / "7/hard.png";
	fs::create_hard_link(m7, o7);
	add(with(App::Convert, {m7, "--resolution", "0.05", "-o", o7, "-q"}), o7, m7);
	const std::string j8 = file("8/map.json", segmentsGeoJson(officeWalls()));
	add(with(App::Match, {j8, sm, "--report", j8, "-q"}), j8, j8);
	const std::string m9 = png("9");
	add(with(App::Match, {m9, sm, "--resolution", "0.05", "--picture", m9, "-q"}), m9, m9);
	const std::string m10 = png("10");
	add(with(App::Merge, {m10, officeCsv("10/b.csv"), "--resolution", "0.05", "--picture", m10, "-q"}), m10, m10);
	const std::string j11 = file("11/a.json", segmentsGeoJson(officeWalls()));
	add(with(App::Merge, {j11, movedCsv("11/b.csv"), "--report", j11, "-q"}), j11, j11);
	const std::string s12 = officeSimplemap("12/x.simplemap.gz"), c12 = file("12/x.json", "[GRID]\nresolution = 0.05\n");
	add(with(App::SlamPost, {s12, "-o", tmp / "12", "--config", c12, "-q", "--max-seconds", "1"}), c12, c12);
	const std::string r13 = officeRawlog("13/x.rawlog"), c13 = file("13/x.yaml", kIcpIni);
	add(with(App::SlamPost, {r13, "-o", tmp / "13", "--icp-config", c13, "-q", "--max-seconds", "1"}), c13, c13);

	std::vector<std::pair<std::string, FileState>> before;
	std::vector<Case> cases;
	for (const auto& x : g) before.push_back({x.input, FileState::of(x.input)}), cases.push_back(x.c);
	expectBadInput(cases);
	for (const auto& [f, s] : before) EXPECT_TRUE(unchanged(f, s));
	EXPECT_TRUE(hiddenTemporaries(tmp.path()).empty()) << join(hiddenTemporaries(tmp.path()));
}

// D8 in every app and role: FIFOs, directories and devices (a symlink to
// /dev/zero with the right extension) are not read, exit 2 naming the path,
// at once.
TEST_F(HostileClass, C02_OnlyRegularFilesAreRead)
{
	const std::string sm = officeSimplemap(), map = officeCsv(), rl = officeRawlog(), yaml = officeYaml();
	const std::string o = outDir();
	std::vector<Case> c;
	auto add = [&](App app, std::vector<std::string> a, const std::string& path) {
		c.push_back({with(app, std::move(a), 5), path, kNotRegular});
	};
	const std::string fpng = fifo("f/m.png"), fini = fifo("f/c.ini"), fcsv = fifo("f/a.csv");
	const std::string frl = fifo("f/s.rawlog"), fsm = fifo("f/s.simplemap.gz"), fgrid = fifo("f/g.gridmap.gz");
	const std::string dsm = tmp / "d/s.simplemap.gz", drl = tmp / "d/s.rawlog", dcsv = tmp / "d/a.csv";
	for (const auto& d : {dsm, drl, dcsv}) fs::create_directories(d);
	const std::string zgrid = link("/dev/zero", "z/g.gridmap"), zcsv = link("/dev/zero", "z/a.csv");
	const std::string zrl = link("/dev/zero", "z/s.rawlog"), zsm = link("/dev/urandom", "z/s.simplemap.gz");
	add(App::Convert, {fpng, "--resolution", "0.05", "-o", o + "/1.csv", "-q"}, fpng);
	add(App::Convert, {fgrid, "-o", o + "/2.csv", "-q"}, fgrid);
	add(App::Convert, {yaml, "--config", fini, "-o", o + "/3.csv", "-q"}, fini);
	add(App::Convert, {zgrid, "-o", o + "/4.csv", "-q"}, zgrid);
	add(App::Merge, {fcsv, map, "-o", o + "/5.csv", "-q"}, fcsv);
	add(App::Merge, {map, movedCsv(), "--config", fini, "-o", o + "/6.csv", "-q"}, fini);
	add(App::Merge, {dcsv, map, "-o", o + "/7.csv", "-q"}, dcsv);
	add(App::Merge, {zcsv, map, "-o", o + "/8.csv", "-q"}, zcsv);
	add(App::Match, {fcsv, sm, "-o", o + "/9.csv", "-q"}, fcsv);
	add(App::Match, {map, frl, "--initial-pose", "0,0,0", "-o", o + "/10.csv", "-q"}, frl);
	add(App::Match, {map, fsm, "-o", o + "/11.csv", "-q"}, fsm);
	add(App::Match, {map, drl, "--initial-pose", "0,0,0", "-o", o + "/12.csv", "-q"}, drl);
	add(App::Match, {map, zrl, "--initial-pose", "0,0,0", "-o", o + "/13.csv", "-q"}, zrl);
	add(App::SlamPost, {fsm, "-o", o, "-q"}, fsm);
	add(App::SlamPost, {frl, "-o", o, "-q"}, frl);
	add(App::SlamPost, {sm, "--config", fini, "-o", o, "-q"}, fini);
	add(App::SlamPost, {rl, "--icp-config", fini, "-o", o, "-q"}, fini);
	add(App::SlamPost, {dsm, "-o", o, "-q"}, dsm);
	add(App::SlamPost, {zsm, "-o", o, "-q"}, zsm);
	const double bound = 2 * ready(App::SlamPost) + 2;	// 8 at a time
	for (const auto& out : expectBadInput(c, 8)) EXPECT_LT(out.seconds, bound) << out.summary();
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}

// D14 in every app: "--" ends the options, after it a leading dash is a name;
// before it, a leading dash is an unknown flag (exit 2), never a file and
// never help.
TEST_F(HostileClass, C03_DoubleDashEndsTheOptions)
{
	officePng("-m.png"), officeCsv("-a.csv"), movedCsv("-b.csv"), officeSimplemap("-s.simplemap.gz");
	std::vector<Launch> runs = {
		with(App::Convert, {"-m.png", "--resolution", "0.05", "-o", "out/1.csv", "-q"}),
		with(App::Merge, {"-a.csv", "-b.csv", "-o", "out/2.csv", "-q"}),
		with(App::Match, {"-a.csv", "-s.simplemap.gz", "-o", "out/3.csv", "-q"}),
		with(App::SlamPost, {"-s.simplemap.gz", "-o", "out/4", "-q", "--max-seconds", "1"}),
		with(App::Convert, {"--resolution", "0.05", "-o", "ok/1.csv", "-q", "--", "-m.png"}),
		with(App::Merge, {"-o", "ok/2.csv", "-q", "--", "-a.csv", "-b.csv"}),
		with(App::Match, {"-o", "ok/3.csv", "-q", "--", "-a.csv", "-s.simplemap.gz"}),
		with(App::SlamPost, {"-o", "ok/4", "-q", "--max-seconds", "1", "--", "-s.simplemap.gz"}),
	};
	for (auto& r : runs) r.cwd = tmp.path();
	const auto out = runAll(runs);
	for (size_t i = 0; i < 4; i++)
	{
		EXPECT_TRUE(badInput(out[i], "-m.png|-a.csv|-s.simplemap.gz", {"unknown", "option", "flag"}));
		EXPECT_FALSE(containsNoCase(out[i].out, "usage")) << out[i].summary();
	}
	EXPECT_FALSE(fs::exists(outDir())) << "a leading-dash argument was read as a file";
	for (size_t i = 4; i < 8; i++) EXPECT_TRUE(exitedWith(out[i], {0}));
	for (const char* f : {"ok/1.csv", "ok/2.csv", "ok/3.csv", "ok/4/-s.csv"}) EXPECT_TRUE(fs::exists(tmp / f)) << f;
}

// D16 for every numeric flag of every app: NaN, infinities, negative, zero
// where it means nothing, huge: exit 2 naming the flag (or its option key).
TEST_F(HostileClass, C04_EveryNumericFlagIsRangeChecked)
{
	const std::string sm = officeSimplemap(), map = officeCsv(), b = movedCsv(), m = officePng(), o = outDir();
	std::vector<Case> c;
	auto conv = [&](const std::string& flag, const std::string& v, const std::string& key = "") {
		const std::string limit = flag == "--max-seconds" ? "--max-generations" : "--max-seconds";
		c.push_back({with(App::Convert, {m, "--resolution", "0.05", flag, v, limit, "1", "-o", o + "/c.csv", "-q"}),
			key.empty() ? flag : flag + "|" + key, {}});
	};
	for (const char* v : {"nan", "-1"}) conv("--max-seconds", v, "max_seconds");
	conv("--max-generations", "-1", "max_generations");
	conv("--seed", "-1", "seed");
	conv("--line-penalty", "nan", "line_penalty");
	conv("--line-cost", "-1", "line_cost");
	for (const char* v : {"nan,0", "1e30,0"}) conv("--origin", v, m);	// or the image that cannot be placed
	for (const char* v : {"0", "99999999999999999999999"}) conv("--max-cells", v);
	for (const char* v : {"nan", "0", "1e-300"})
		c.push_back({with(App::Convert, {m, "--resolution", v, "-o", o + "/r.csv", "-q"}), "--resolution|" + m, {}});
	for (const char* v : {"nan", "0", "1e-300"})
		c.push_back({with(App::SlamPost, {sm, "--resolution", v, "-o", o, "-q", "--max-seconds", "1"}), "--resolution", {}});
	for (const char* v : {"nan", "-1"})
		c.push_back({with(App::SlamPost, {sm, "--max-seconds", v, "-o", o, "-q"}), "--max-seconds|max_seconds", {}});
	for (const char* v : {"-1", "12", "99999999999"})
		c.push_back({with(App::Match, {map, sm, "--index", v, "-o", o + "/i.csv", "-q"}), "--index", {}});
	c.push_back({with(App::Match, {map, sm, "--guess", "nan,0,0", "-o", o + "/g.csv", "-q"}), "--guess", {}});
	c.push_back({with(App::Match, {m, sm, "--resolution", "-1", "-o", o + "/m.csv", "-q"}), "--resolution", {}});
	for (const char* v : {"-1", "2", "nan"})
		c.push_back({with(App::Merge, {map, b, "--min-confidence", v, "-o", o + "/x.csv", "-q"}),
			"--min-confidence|accept_confidence", {}});
	c.push_back({with(App::Merge, {m, map, "--resolution", "nan", "-o", o + "/y.csv", "-q"}), "--resolution", {}});
	expectBadInput(c);
	EXPECT_FALSE(fs::exists(o)) << "an out-of-range value wrote outputs";
}

// D16 in every section of every app: a key given twice is an error naming it
// (the last does not win silently), in INI files and in ROS YAML.
TEST_F(HostileClass, C05_DuplicatedKeysAreErrors)
{
	const std::string sm = officeSimplemap(), map = officeCsv(), b = movedCsv(), rl = officeRawlog(), o = outDir();
	const std::string yaml = officeYaml();
	auto ini = [&](const std::string& name, const std::string& section, const std::string& key, const std::string& v1,
				   const std::string& v2) {
		return file(name, "[" + section + "]\n" + key + " = " + v1 + "\n" + key + " = " + v2 + "\n");
	};
	const std::string rpv = ini("rpv.ini", "RPV", "line_cost", "0.18", "0.3");
	const std::string match = ini("match.ini", "MATCH", "kernel", "huber", "tukey");
	const std::string merge = ini("merge.ini", "MERGE", "max_segments", "200", "300");
	const std::string mm = file("mm.ini", "[MERGE]\nseed = 1\n[MERGE_MATCH]\nkernel = huber\nkernel = tukey\n");
	const std::string grid = ini("grid.ini", "GRID", "resolution", "0.05", "0.1");
	const std::string ins = ini("ins.ini", "GRID_INSERTION", "maxOccupancyUpdateCertainty", "0.65", "0.8");
	const std::string icp = file("icp.ini", icpIniWith("maxIterations = 80", "maxIterations = 80\nmaxIterations = 20"));
	const std::string y_res = file("res.yaml", rosYaml("office.png") + "resolution: 0.1\n");
	const std::string y_img = file("img.yaml", rosYaml("office.png") + "image: office.png\n");
	const std::string y_org = file("org.yaml", rosYaml("office.png") + "origin: [0, 0, 0]\n");
	expectBadInput({{with(App::Convert, {yaml, "--config", rpv, "-o", o + "/1.csv", "-q"}), rpv, {"line_cost"}},
		{with(App::Merge, {map, b, "--config", rpv, "-o", o + "/2.csv", "-q"}), rpv, {"line_cost"}},
		{with(App::Match, {map, sm, "--config", rpv, "-o", o + "/3.csv", "-q"}), rpv, {"line_cost"}},
		{with(App::SlamPost, {sm, "--config", rpv, "-o", o, "-q"}), rpv, {"line_cost"}},
		{with(App::Match, {map, sm, "--config", match, "-o", o + "/4.csv", "-q"}), match, {"kernel"}},
		{with(App::Merge, {map, b, "--config", merge, "-o", o + "/5.csv", "-q"}), merge, {"max_segments"}},
		{with(App::Merge, {map, b, "--config", mm, "-o", o + "/6.csv", "-q"}), mm, {"kernel"}},
		{with(App::SlamPost, {sm, "--config", grid, "-o", o, "-q"}), grid, {"resolution"}},
		{with(App::SlamPost, {sm, "--config", ins, "-o", o, "-q"}), ins, {"maxOccupancyUpdateCertainty"}},
		{with(App::SlamPost, {rl, "--icp-config", icp, "-o", o, "-q"}), icp, {"maxIterations"}},
		{with(App::Convert, {y_res, "-o", o + "/7.csv", "-q"}), y_res, {"resolution"}},
		{with(App::Merge, {y_img, map, "-o", o + "/8.csv", "-q"}), y_img, {"image"}},
		{with(App::Match, {y_org, sm, "-o", o + "/9.csv", "-q"}), y_org, {"origin"}}});
	EXPECT_FALSE(fs::exists(o)) << "a duplicated key wrote outputs";
}

// D12 and D18 for the other MRPT formats: a cut or bit-flipped simplemap or
// gridmap, a rawlog followed by junk: exit 2 naming it, in one line.
TEST_F(HostileClass, C06_DamagedMrptFilesAreErrors)
{
	const std::string smb = simplemapBytes(makeSimpleMap(12)), smz = gzip(smb);
	const std::string grid = gzip(gridmapBytes(officeGrid()));
	std::string flipped_sm = smz, flipped_grid = grid;
	flipBits(flipped_sm, 5, 1, 20, flipped_sm.size() - 8);
	flipBits(flipped_grid, 5, 1, 20, flipped_grid.size() - 8);
	std::string junk(300, '\0');
	flipBits(junk, 1200, 2, 0, junk.size());
	const std::vector<std::string> sms = {file("cut.simplemap", smb.substr(0, smb.size() / 2)),
		file("cut.simplemap.gz", smz.substr(0, smz.size() / 2)), file("flip.simplemap.gz", flipped_sm)};
	const std::vector<std::string> grids = {file("cut.gridmap.gz", grid.substr(0, grid.size() / 2)),
		file("flip.gridmap.gz", flipped_grid)};
	const std::string rl = file("junk.rawlog", rawlogBytes(makeRawlog(20)) + junk);
	const std::string map = officeCsv(), o = outDir();
	std::vector<Case> c;
	for (const auto& f : sms)
	{
		c.push_back({with(App::SlamPost, {f, "-o", o, "-q", "--max-seconds", "1"}), f, kDamaged});
		c.push_back({with(App::Match, {map, f, "-o", o + "/p.csv", "-q"}), f, kDamaged});
	}
	c.push_back({with(App::Convert, {grids[0], "-o", o + "/c.csv", "-q"}), grids[0], kDamaged});
	c.push_back({with(App::Match, {grids[0], officeSimplemap(), "-o", o + "/g.csv", "-q"}), grids[0], kDamaged});
	c.push_back({with(App::Merge, {grids[1], map, "-o", o + "/m.csv", "-q"}), grids[1], kDamaged});
	c.push_back({with(App::SlamPost, {rl, "-o", o, "-q", "--max-seconds", "1"}), rl, kDamaged});
	c.push_back({with(App::Match, {map, rl, "--initial-pose", "1.5,1.5,0", "-o", o + "/p.csv", "-q"}), rl, kDamaged});
	expectBadInput(c);
	EXPECT_FALSE(fs::exists(o)) << "a damaged file wrote outputs";
}

// D13 for outputs too: any file name (bytes that are not UTF-8, a newline,
// quotes, a backslash) works for inputs and outputs of every app, every
// output is written, and the JSON reports parse.
TEST_F(HostileClass, C07_AnyFileNameWorks)
{
	const std::string odd = "o\xff \"q\" \\ \x01";
	const std::string png = officePng("in\n" + odd + ".png"), sm = officeSimplemap("s" + odd + ".simplemap.gz");
	const std::string a = officeCsv("a" + odd + ".csv"), b = movedCsv();
	const std::string d = tmp / ("out" + odd);
	const auto out = runAll({with(App::Convert, {png, "--resolution", "0.05", "-o", d + "/c" + odd + ".json", "-o",
								 d + "/c" + odd + ".csv", "--plot", d + "/p" + odd + ".svg", "-q"}),
		with(App::SlamPost, {sm, "-o", d + "/slam", "-q", "--max-seconds", "1"}),
		with(App::Merge, {a, b, "-o", d + "/m" + odd + ".geojson", "--report", d + "/m" + odd + ".json", "-q"}),
		with(App::Match, {a, sm, "-o", d + "/p" + odd + ".csv", "--report", d + "/r" + odd + ".json", "-q"})});
	for (const auto& o : out) EXPECT_TRUE(exitedWith(o, {0}));
	for (const std::string& f : std::vector<std::string>{"c" + odd + ".json", "m" + odd + ".json", "r" + odd + ".json", "m" + odd + ".geojson",
			 "slam/s" + odd + ".json"})
		EXPECT_TRUE(parsesAsJson(d + "/" + f));
	EXPECT_TRUE(isSegmentCsv(d + "/c" + odd + ".csv"));
	EXPECT_TRUE(fs::exists(d + "/p" + odd + ".svg"));
	EXPECT_EQ(csvRows(d + "/p" + odd + ".csv"), 12) << "one pose per keyframe";
	EXPECT_EQ(listFiles(d + "/slam").size(), 9u) << join(listFiles(d + "/slam"));
}

// D6 in the other apps and inputs: the first SIGINT / SIGTERM ends a run
// within 2 s (exit 130 / 143, not killed by the signal) while rpv-merge and
// rpv-match vectorize a dense grid and while rpv-slam-post runs its ICP-SLAM;
// [RPV] max_seconds bounds them as --max-seconds bounds rpv-convert (on
// random cells too).
TEST_F(HostileClass, C08_SignalsAndTimeBoundEveryApp)
{
	const std::string black = tmp / "black.png", noise = tmp / "noise.png";
	writeImage(black, cv::Mat(1000, 1000, CV_8UC1, cv::Scalar(0)));
	cv::Mat n(800, 800, CV_8UC1);
	cv::randu(n, 0, 256);
	writeImage(noise, n);
	const std::string map = officeCsv(), sm = officeSimplemap(), o = outDir();
	const std::string fast = file("fast.ini", "[RPV]\nmax_seconds = 1\n");
	const std::string rl = officeRawlog("long.rawlog", 1500);
	const double rm = ready(App::Merge), ra = ready(App::Match), rs = ready(App::SlamPost), rc = ready(App::Convert);
	const double rl_ready = ready(App::Localize);
	const std::vector<Launch> sig = {
		signalled(with(App::Merge, {black, map, "--resolution", "0.05", "-o", o + "/m.csv", "-q"}, 5 + rm, 4 * kGiB), SIGTERM, 1.5 + rm),
		signalled(with(App::Match, {black, sm, "--resolution", "0.05", "-o", o + "/p.csv", "-q"}, 5 + ra, 4 * kGiB), SIGINT, 1.5 + ra),
		signalled(with(App::SlamPost, {rl, "-o", o + "/slam", "-q"}, 5 + rs, 4 * kGiB), SIGTERM, 1.5 + rs),
		// rpv-localize: a long rawlog with many particles; the path so far is written.
		signalled(with(App::Localize, {map, rl, "--global", "--particles", "50000", "-o", o + "/l.csv", "-q"}, 5 + rl_ready, 4 * kGiB),
			SIGINT, 1.5 + rl_ready)};
	for (const auto& r : sig)
	{
		const Outcome out = run(r);
		SCOPED_TRACE(out.command);
		EXPECT_TRUE(exitedWith(out, {128 + r.signal}));
		EXPECT_LE(out.after_signal_s, 2.0) << out.summary();
	}
	EXPECT_TRUE(fs::exists(o + "/l.csv")) << "rpv-localize writes the path so far after SIGINT";
	const std::vector<Launch> timed = {
		with(App::Merge, {black, map, "--resolution", "0.05", "--config", fast, "-o", o + "/t.csv", "-q"}, 10 + rm, 4 * kGiB),
		with(App::Convert, {noise, "--resolution", "0.05", "--max-seconds", "1", "-o", o + "/n.csv", "-q"}, 10 + rc, 4 * kGiB)};
	for (const auto& r : timed)
	{
		const Outcome out = run(r);
		EXPECT_TRUE(endedByItself(out));
		EXPECT_LE(out.seconds, 1 + 1 + std::max(rm, rc) + kDenseMapSlack)
			<< "max_seconds 1 (+1 s, + start-up, load, evidence, write): " << out.summary();
	}
	EXPECT_TRUE(hiddenTemporaries(o).empty()) << join(hiddenTemporaries(o));
}

// D4 in every app: every grid sized from user input (an image header, a
// gridmap's limits, --max-cells, the insertion distance) is checked before it
// is allocated: exit 2 naming the file, quickly, under 2 GiB.
TEST_F(HostileClass, C09_GridSizesAreBoundedBeforeAllocation)
{
	const std::string huge_png = file("huge.png", pngClaiming(100000, 100000));
	const std::string huge_pgm = file("huge.pgm", pgmClaiming(100000, 100000));
	std::string gb = gridmapBytes(officeGrid());
	putU32(gb, find(gb, floatBytes(12.5f)), 0x7e967699);  // x_max = 1e38
	const std::string wide = file("wide.gridmap", gb);
	ScanSpec gaps;
	gaps.invalid_every = 10;
	const std::string sm = officeSimplemap("gaps.simplemap.gz", gaps);
	const std::string far = file("far.ini", "[GRID_INSERTION]\nmaxDistanceInsertion = 1e5\n");
	const std::string o = outDir(), sm2 = officeSimplemap();
	const std::vector<std::string> words = {"cells", "too large", "limit"};
	std::vector<Case> c;
	for (const auto& f : {huge_png, huge_pgm})
	{
		c.push_back({with(App::Convert, {f, "--resolution", "0.05", "-o", o + "/1.csv", "-q"}), f, words});
		c.push_back({with(App::Merge, {f, officeCsv(), "--resolution", "0.05", "-o", o + "/2.csv", "-q"}), f, words});
		c.push_back({with(App::Match, {f, sm2, "--resolution", "0.05", "-o", o + "/3.csv", "-q"}), f, words});
	}
	c.push_back({with(App::Convert, {wide, "-o", o + "/4.csv", "-q"}), wide, {"limit", "cells", "invalid"}});
	c.push_back({with(App::Match, {wide, sm2, "-o", o + "/5.csv", "-q"}), wide, {"limit", "cells", "invalid"}});
	c.push_back({with(App::SlamPost, {sm, "--config", far, "-o", o, "-q", "--max-seconds", "1"}, 8), far + "|" + sm,
		{"cells", "maxDistanceInsertion"}});
	c.push_back({with(App::SlamPost, {sm2, "--max-cells", "1000", "-o", o, "-q", "--max-seconds", "1"}), sm2, {"cells"}});
	for (const auto& out : expectBadInput(c)) EXPECT_LT(out.seconds, ready(App::SlamPost) + 3.5) << out.summary();
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}

// Zero-byte and truncated files of every format in every app that reads it:
// exit 2 naming the file, in one line.
TEST_F(HostileClass, C10_EmptyAndTruncatedFiles)
{
	const std::string sm = officeSimplemap(), map = officeCsv(), o = outDir();
	std::vector<Case> c;
	auto empty = [&](const std::string& name) { return file("empty/" + name, ""); };
	for (const char* n : {"e.yaml", "e.gridmap.gz", "e.png"})
	{
		const std::string f = empty(n);
		c.push_back({with(App::Convert, {f, "--resolution", "0.05", "-o", o + "/1.csv", "-q"}), f, {}});
	}
	for (const char* n : {"e.gridmap", "e.pgm"})
	{
		const std::string f = empty(n);
		c.push_back({with(App::Merge, {f, map, "--resolution", "0.05", "-o", o + "/2.csv", "-q"}), f, {}});
	}
	const std::string ecsv = empty("e.csv"), egj = empty("e.geojson");
	c.push_back({with(App::Merge, {ecsv, map, "-o", o + "/3.csv", "-q"}), ecsv, {}});
	c.push_back({with(App::Match, {egj, sm, "-o", o + "/4.csv", "-q"}), egj, {}});
	const std::string esm = empty("e.simplemap"), esmz = empty("e.simplemap.gz");
	const std::string erl = empty("e.rawlog"), erlz = empty("e.rawlog.gz");
	c.push_back({with(App::SlamPost, {esm, "-o", o, "-q"}), esm, {}});
	c.push_back({with(App::SlamPost, {erlz, "-o", o, "-q"}), erlz, {}});
	c.push_back({with(App::Match, {map, esmz, "-o", o + "/5.csv", "-q"}), esmz, {}});
	c.push_back({with(App::Match, {map, erl, "--initial-pose", "0,0,0", "-o", o + "/6.csv", "-q"}), erl, {}});
	writeImage(tmp / "whole.png", officeImage());
	const std::string png = readBytes(tmp / "whole.png");
	const std::string cut_png = file("cut/m.png", png.substr(0, png.size() / 2));
	const std::string csv = segmentsCsv(officeWalls()), cut_csv = file("cut/a.csv", csv.substr(0, csv.size() - 9));
	const std::string gj = segmentsGeoJson(officeWalls()), cut_gj = file("cut/a.geojson", gj.substr(0, gj.size() / 2));
	const std::string cut_yaml = file("cut/m.yaml", "image: whole.png\nresolution: 0.0");
	c.push_back({with(App::Convert, {cut_png, "--resolution", "0.05", "-o", o + "/6.csv", "-q"}), cut_png, kDamaged});
	c.push_back({with(App::Merge, {cut_csv, map, "-o", o + "/7.csv", "-q"}), cut_csv, {}});
	c.push_back({with(App::Merge, {cut_gj, map, "-o", o + "/8.csv", "-q"}), cut_gj, {}});
	c.push_back({with(App::Convert, {cut_yaml, "-o", o + "/9.csv", "-q"}), cut_yaml, {"resolution"}});
	expectBadInput(c);
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}

// Gzip bombs: a few hundred KB of gzip holding a scan of 2^27 real ranges
// (640 MiB) in a simplemap and in a rawlog: refused as an implausible count,
// quickly, without GBs of memory.
TEST_F(HostileClass, C11_GzipBombs)
{
	const std::string sm = file("bomb.simplemap.gz", scanBombGz(uint32_t(1) << 27, false));
	const std::string rl = file("bomb.rawlog.gz", scanBombGz(uint32_t(1) << 27, true));
	const std::string map = officeCsv(), o = outDir();
	const auto out = expectBadInput({{with(App::SlamPost, {sm, "-o", o, "-q"}), sm, kDamaged},
		{with(App::Match, {map, sm, "-o", o + "/1.csv", "-q"}), sm, kDamaged},
		{with(App::SlamPost, {rl, "-o", o, "-q"}), rl, kDamaged},
		{with(App::Match, {map, rl, "--initial-pose", "0,0,0", "-o", o + "/2.csv", "-q"}), rl, kDamaged}}, 2);
	for (const auto& x : out)
	{
		EXPECT_LT(x.seconds, ready(App::SlamPost) + 4) << x.summary();
		EXPECT_LT(x.max_rss_mb, 1024) << x.summary();
	}
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}

// Vector files that lie: NaN / inf coordinates, JSON nested 100000 deep, a
// CSV that is not x1,y1,x2,y2 (rpv-match's poses, 18 columns): exit 2 naming
// the file.
TEST_F(HostileClass, C12_VectorFilesThatLie)
{
	const std::string sm = officeSimplemap(), b = movedCsv(), o = outDir();
	const std::string nan_csv = file("nan.csv", segmentsCsv(officeWalls()) + "nan,0,1,1\n");
	const std::string inf_csv = file("inf.csv", segmentsCsv(officeWalls()) + "0,inf,1,1\n");
	const std::string deep = file("deep.geojson", std::string(100000, '[') + std::string(100000, ']'));
	std::string poses = "# rpv-match: poses\nindex,guess_x,guess_y,guess_phi,x,y,phi,ok,converged,degenerate,"
						"inlier_ratio,rms,iterations,min_eigenvalue,sigma_x,sigma_y,sigma_phi,time_ms\n";
	for (int i = 0; i < 12; i++)
		poses += std::to_string(i) + ",1.5,1.5,0,1.49,1.51,0.01,1,1,0,0.99,0.01,11,0.26,0.002,0.002,0.0006,0.3\n";
	const std::string wrong = file("poses.csv", poses);
	std::vector<Case> c;
	for (const auto& f : {nan_csv, inf_csv, deep, wrong})
	{
		c.push_back({with(App::Merge, {f, b, "-o", o + "/1.csv", "-q"}), f, {}});
		c.push_back({with(App::Match, {f, sm, "-o", o + "/2.csv", "-q"}), f, {}});
	}
	expectBadInput(c);
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}

// A map merged with itself (or with a copy, or moved): found, exit 0, the
// identity. Walls that cross each other (junctions) must not count against a
// perfect alignment.
TEST_F(HostileClass, C13_MergeAMapWithItself)
{
	const std::string office = officeCsv(), floor = file("floor.csv", segmentsCsv(corridorFloor()));
	const std::string cross = file("cross.csv", segmentsCsv(crossingWalls()));
	const std::string cross_copy = file("copy/cross.csv", segmentsCsv(crossingWalls()));
	const std::string cross_moved = file("cross_moved.csv", segmentsCsv(moved(crossingWalls(), 1.0, 2.0, 0.3)));
	const std::string d = outDir();
	const auto out = runAll({with(App::Merge, {office, office, "--report", d + "/1.json", "-q"}),
		with(App::Merge, {floor, floor, "--report", d + "/2.json", "-q"}),
		with(App::Merge, {cross, cross, "--report", d + "/3.json", "-q"}),
		with(App::Merge, {cross, cross_copy, "--report", d + "/4.json", "-q"}),
		with(App::Merge, {cross, cross_moved, "--report", d + "/5.json", "-q"})});
	for (size_t i = 0; i < out.size(); i++)
	{
		SCOPED_TRACE(out[i].command);
		EXPECT_TRUE(exitedWith(out[i], {0}));
		json j;
		if (readJson(d + "/" + std::to_string(i + 1) + ".json", j) && j["x"].is_number() && i < 4)
		{
			EXPECT_NEAR(j["x"].get<double>(), 0, 0.02);
			EXPECT_NEAR(j["y"].get<double>(), 0, 0.02);
			EXPECT_NEAR(j["phi"].get<double>(), 0, 0.002);
		}
	}
}

// An output folder that cannot be written (read-only): exit 1 naming it, no
// crash, nothing left behind; the inputs next to it untouched.
TEST_F(HostileClass, C14_ReadOnlyOutputFolder)
{
	if (geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
	const std::string ro = tmp / "ro";
	const std::string map = officeCsv("ro/a.csv"), sm = officeSimplemap("ro/s.simplemap.gz");
	const FileState before = FileState::of(map);
	fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
	const auto out = runAll({with(App::Convert, {officeYaml(), "-o", ro + "/x.csv", "-q"}),
		with(App::Merge, {map, movedCsv(), "-o", ro + "/m.csv", "-q"}),
		with(App::Match, {map, sm, "-o", ro + "/p.csv", "-q"}),
		with(App::SlamPost, {sm, "-o", ro, "-q", "--max-seconds", "1"})});
	for (const auto& o : out)
	{
		EXPECT_TRUE(exitedWith(o, {1}));
		EXPECT_TRUE(contains(o.err, ro)) << o.summary();
		EXPECT_EQ(backtraceLine(o.err), "") << o.summary();
	}
	EXPECT_TRUE(unchanged(map, before));
	EXPECT_TRUE(holdsExactly(ro, {"a.csv", "s.simplemap.gz"}));
}

// Two outputs of one run that are the same file (rpv-convert refuses -o
// x.svg --plot x.svg; rpv-merge writes -o x.svg and --picture x.svg, two
// different pictures, over each other): exit 2 naming it, nothing written.
TEST_F(HostileClass, C15_TwoOutputsOfOneRunAreTheSameFile)
{
	const std::string a = officeCsv(), b = movedCsv(), yaml = officeYaml(), d = outDir();
	const std::vector<std::string> words = {"twice", "same", "both"};
	expectBadInput({{with(App::Convert, {yaml, "-o", d + "/1.svg", "--plot", d + "/1.svg", "-q"}), "1.svg", words},
		{with(App::Merge, {a, b, "-o", d + "/2.svg", "--picture", d + "/2.svg", "-q"}), "2.svg", words},
		{with(App::Merge, {a, b, "-o", d + "/3.svg", "--picture", d + "/./3.svg", "-q"}), "3.svg", words}});
	EXPECT_FALSE(fs::exists(d)) << "colliding outputs were written";
}

// D2 and D3 for the rest of a keyframe: a pose of NaN or 1e30, a scan
// aperture of NaN, a sensor pose 1e30 m away: rpv-slam-post aborts on MRPT's
// assertions (resizeGrid, internal_insertObservation) or exits 1 with a
// backtrace, rpv-match aligns from them silently. Exit 2 naming the file.
TEST_F(HostileClass, C16_KeyframeContentIsValidated)
{
	using Scan = mrpt::obs::CObservation2DRangeScan;
	const std::string map = officeCsv(), o = outDir();
	const std::vector<std::string> files = {
		file("pose_nan.simplemap.gz", gzip(simplemapBytes(simplemapWithPose(12, 3, std::nan(""), 1.5, 0)))),
		file("pose_far.simplemap.gz", gzip(simplemapBytes(simplemapWithPose(12, 3, 1e30, 1.5, 0)))),
		file("aperture_nan.simplemap.gz", gzip(simplemapBytes(simplemapWithScans(12, [](Scan& s) { s.aperture = NAN; })))),
		file("sensor_far.simplemap.gz", gzip(simplemapBytes(simplemapWithScans(12, [](Scan& s) {
			s.sensorPose = mrpt::poses::CPose3D(1e30, 0, 0, 0, 0, 0);
		}))))};
	std::vector<Case> c;
	for (const auto& f : files)
	{
		c.push_back({with(App::SlamPost, {f, "-o", o, "-q", "--max-seconds", "1"}), f, {}});
		c.push_back({with(App::Match, {map, f, "-o", o + "/p.csv", "-q"}), f, {}});
	}
	expectBadInput(c);
	EXPECT_FALSE(fs::exists(o)) << "bad input wrote outputs";
}
