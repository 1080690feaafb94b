// rpv-slam-post, rpv-match and rpv-merge run as subprocesses: their outputs
// parsed back against the truth of synthetic inputs, and every bad input
// (missing, corrupt, empty simplemap, ...) exits 2 with a message naming the
// file and writes nothing; non-overlapping maps make rpv-merge exit 3.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/segment_map_file.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/maps/CSegmentMap.h>
#include <mrpt_rpv/maps/localization.h>
#include <mrpt_rpv/align/merging.h>
#include <nlohmann/json.hpp>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "synthetic.h"

using namespace rpv_match_test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
struct Run
{
	int code = -1;
	std::string out, err;
};

std::string slurp(const std::string& p)
{
	std::ifstream f(p, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

/** A fresh folder, removed at the end. */
class TempDir
{
   public:
	TempDir()
	{
		std::string t = (fs::temp_directory_path() / "rpv-match-test-XXXXXX").string();
		if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
		m_path = t;
	}
	~TempDir() { fs::remove_all(m_path); }
	std::string operator/(const std::string& n) const { return (m_path / n).string(); }
	size_t count() const { return size_t(std::distance(fs::directory_iterator(m_path), fs::directory_iterator())); }

   private:
	fs::path m_path;
};

Run runApp(const std::string& exe, const std::vector<std::string>& args)
{
	TempDir logs;
	const std::string out = logs / "out", err = logs / "err";
	const pid_t pid = fork();
	if (pid == 0)
	{
		const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
		const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
		dup2(o, 1), dup2(e, 2);
		std::vector<char*> argv{const_cast<char*>(exe.c_str())};
		for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
		argv.push_back(nullptr);
		execv(exe.c_str(), argv.data());
		_exit(127);
	}
	int status = 0;
	waitpid(pid, &status, 0);
	return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), slurp(out), slurp(err)};
}

Run slamPost(const std::vector<std::string>& a) { return runApp(RPV_SLAM_POST_EXE, a); }
Run match(const std::vector<std::string>& a) { return runApp(RPV_MATCH_EXE, a); }
Run merge(const std::vector<std::string>& a) { return runApp(RPV_MERGE_EXE, a); }
Run localize(const std::vector<std::string>& a) { return runApp(RPV_LOCALIZE_EXE, a); }

/** The floor plan with a second wing (as merging_test's). */
std::vector<TSegment2D> building()
{
	auto segs = floorPlan();
	auto S = [](double x1, double y1, double x2, double y2) { return TSegment2D(TPoint2D(x1, y1), TPoint2D(x2, y2)); };
	for (const auto& s : {S(20, 0, 28, 0), S(28, 0, 28, 9), S(28, 9, 22, 9), S(22, 9, 22, 7), S(24, 3, 26, 3),
			 S(26, 3, 26, 6), S(18.5, 10, 21, 12.5)})
		segs.push_back(s);
	return segs;
}

/** A path through the building's free space. */
std::vector<TPose2D> truePath()
{
	return {{2, 2.5, 0}, {4, 3.5, 1.2}, {4, 6.5, 0.8}, {7, 7, 0}, {10, 6.5, -0.3}, {13, 5.5, -0.5}, {16, 5, 0},
		{18, 5.5, 0.5}, {15, 9, 2.0}, {12, 10, 2.5}};
}

mrpt::obs::CSensoryFrame frameWithScan(const TPose2D& p, double t = 0)
{
	mrpt::obs::CSensoryFrame sf;
	auto scan = mrpt::obs::CObservation2DRangeScan::Create(makeScan(building(), p, 20, 361, M_PI * 1.5));
	if (t > 0) scan->timestamp = mrpt::Clock::fromDouble(t);
	sf.insert(scan);
	return sf;
}

/** A simplemap of scans at the true poses, stored with the given offsets. */
void writeSimpleMap(const std::string& path, const TPose2D& offset = {0, 0, 0}, size_t n = 99)
{
	mrpt::maps::CSimpleMap sm;
	const auto ps = truePath();
	for (size_t i = 0; i < ps.size() && i < n; i++)
	{
		const TPose2D stored{ps[i].x + offset.x, ps[i].y + offset.y, ps[i].phi + offset.phi};
		sm.insert(mrpt::poses::CPose3DPDFGaussian(mrpt::poses::CPose3D(mrpt::poses::CPose2D(stored))),
			frameWithScan(ps[i]));
	}
	ASSERT_TRUE(sm.saveToFile(path));
}

/** A rawlog (action/observation pairs) along the true path, exact odometry;
 * without timestamps MRPT's ICP map builder refuses it. */
void writeRawlog(const std::string& path, bool timestamps = true)
{
	mrpt::obs::CRawlog rl;
	const auto ps = truePath();
	for (size_t i = 0; i < ps.size(); i++)
	{
		if (i > 0)
		{
			mrpt::obs::CActionRobotMovement2D mv;
			mv.computeFromOdometry(mrpt::poses::CPose2D(ps[i] - ps[i - 1]), {});
			if (timestamps) mv.timestamp = mrpt::Clock::fromDouble(1000.0 + double(i) - 0.5);
			mrpt::obs::CActionCollection acts;
			acts.insert(mv);
			rl.insert(acts);
		}
		auto sf = frameWithScan(ps[i], timestamps ? 1000.0 + double(i) : 0.0);
		rl.insert(sf);
	}
	ASSERT_TRUE(rl.saveToRawLogFile(path));
}

void writeText(const std::string& path, const std::string& s) { std::ofstream(path, std::ios::binary) << s; }

void writeCsv(const std::string& path, const std::vector<TSegment2D>& segs)
{
	mrpt_rpv::io::writeSegmentsCsv(path, {segs, {}});
}

std::string exactMatchIni(const TempDir& d)
{
	const std::string p = d / "exact.ini";
	writeText(p, "[MATCH]\nsurface_offset = 0\n");
	return p;
}

bool mentions(const Run& r, const std::string& what) { return r.err.find(what) != std::string::npos; }

/** Rows of rpv-match's CSV: index, guess (3), pose (3), ok, ... */
std::vector<std::vector<double>> csvRows(const std::string& path)
{
	std::vector<std::vector<double>> rows;
	std::ifstream f(path);
	for (std::string line; std::getline(f, line);)
	{
		if (line.empty() || line[0] == '#' || line[0] == 'i') continue;
		std::vector<double> r;
		std::stringstream ss(line);
		for (std::string v; std::getline(ss, v, ',');) r.push_back(std::stod(v));
		rows.push_back(r);
	}
	return rows;
}
}  // namespace

// --- rpv-merge ---------------------------------------------------------------------

TEST(RpvMerge, RecoversTheTransformAndWritesEverything)
{
	TempDir d;
	const TPose2D T{5.5, -3.25, 1.1};  // pose of B's frame in A's frame
	writeCsv(d / "a.csv", building());
	writeCsv(d / "b.csv", mrpt_rpv::transformSegments(building(), TPose2D(0, 0, 0) - T));
	const auto r = merge({d / "a.csv", d / "b.csv", "-o", d / "m.csv", "-o", d / "m.geojson", "-o", d / "m.svg",
		"--report", d / "r.json", "--picture", d / "p.png"});
	ASSERT_EQ(r.code, 0) << r.err;
	const json j = json::parse(slurp(d / "r.json"));
	EXPECT_NEAR(j["x"].get<double>(), T.x, 1e-3);
	EXPECT_NEAR(j["y"].get<double>(), T.y, 1e-3);
	EXPECT_NEAR(j["phi"].get<double>(), T.phi, 1e-4);
	EXPECT_GT(j["confidence"].get<double>(), 0.9);
	EXPECT_TRUE(j["overlap"].get<bool>());
	EXPECT_GT(j["inliers"]["inlier_ratio_b"].get<double>(), 0.99);
	// B duplicates A: the merged map is A.
	EXPECT_EQ(mrpt_rpv::io::readSegmentsCsv(d / "m.csv").segments.size(), building().size());
	EXPECT_EQ(mrpt_rpv::io::readSegmentsGeoJson(d / "m.geojson").segments.size(), building().size());
	EXPECT_NE(slurp(d / "m.svg").find("B moved into A"), std::string::npos);
	EXPECT_GT(fs::file_size(d / "p.png"), 1000u);
}

TEST(RpvMerge, GridMapInputIsVectorizedFirst)
{
	TempDir d;
	const std::string grid = std::string(RPV_SHARE_DIR) + "/maps/localization_demo.gridmap.gz";
	ASSERT_EQ(merge({grid, grid, "--report", d / "r.json", "-q"}).code, 0);
	const json j = json::parse(slurp(d / "r.json"));
	EXPECT_NEAR(j["x"].get<double>(), 0, 0.01);
	EXPECT_NEAR(j["y"].get<double>(), 0, 0.01);
	EXPECT_NEAR(j["phi"].get<double>(), 0, 1e-3);
	EXPECT_EQ(j["a"]["kind"], "gridmap.gz");
}

TEST(RpvMerge, NonOverlappingMapsExit3WithALowConfidenceAndNoPose)
{
	TempDir d;
	std::vector<TSegment2D> grid_of_rooms;
	for (int i = 0; i <= 3; i++)
		for (int j = 0; j < 2; j++)
		{
			grid_of_rooms.emplace_back(TPoint2D(4.0 * i, 4.0 * j), TPoint2D(4.0 * i, 4.0 * j + 1.5));
			grid_of_rooms.emplace_back(TPoint2D(4.0 * i, 4.0 * j + 2.5), TPoint2D(4.0 * i, 4.0 * j + 4));
		}
	for (int j = 0; j <= 2; j++) grid_of_rooms.emplace_back(TPoint2D(0, 4.0 * j), TPoint2D(12, 4.0 * j));
	writeCsv(d / "a.csv", building());
	writeCsv(d / "b.csv", grid_of_rooms);
	const auto r = merge({d / "a.csv", d / "b.csv", "-o", d / "m.csv", "--report", d / "r.json"});
	EXPECT_EQ(r.code, 3) << r.err;
	EXPECT_TRUE(mentions(r, "do not overlap")) << r.err;
	EXPECT_FALSE(fs::exists(d / "m.csv"));
	const json j = json::parse(slurp(d / "r.json"));
	EXPECT_FALSE(j["overlap"].get<bool>());
	EXPECT_LT(j["confidence"].get<double>(), 0.5);
	EXPECT_TRUE(j["x"].is_null());
	EXPECT_TRUE(j["phi"].is_null());
}

TEST(RpvMerge, BadInputExits2NamingTheFileAndWritesNothing)
{
	TempDir d;
	writeCsv(d / "a.csv", building());
	writeText(d / "garbage.csv", "x1,y1,x2,y2\n1,2,3\n");
	writeText(d / "empty.csv", "x1,y1,x2,y2\n");
	writeText(d / "corrupt.gridmap.gz", "this is not a gridmap at all");
	writeText(d / "bad.ini", "[MERGE]\ncandidatez = 3\n");
	struct Case
	{
		std::vector<std::string> args;
		std::string mention;
	};
	const std::vector<Case> cases = {
		{{d / "missing.csv", d / "a.csv"}, "missing.csv: no such file"},
		{{d / "a.csv", d / "garbage.csv"}, "garbage.csv:2"},
		{{d / "a.csv", d / "empty.csv"}, "empty.csv: the vector map holds no segments"},
		{{d / "corrupt.gridmap.gz", d / "a.csv"}, "corrupt.gridmap.gz"},
		{{d / "a.csv", d / "a.csv", "--config", d / "bad.ini"}, "candidatez"},
		{{d / "a.csv", d / "a.csv", "-o", d / "m.dxf"}, "m.dxf: unknown output extension"},
		{{d / "a.csv"}, "give the two maps A and B"},
	};
	for (const auto& c : cases)
	{
		auto args = c.args;
		args.insert(args.end(), {"--report", d / "r.json", "-o", d / "m.csv"});
		const auto r = merge(args);
		EXPECT_EQ(r.code, 2) << c.mention << ": " << r.err;
		EXPECT_TRUE(mentions(r, c.mention)) << "expected '" << c.mention << "' in: " << r.err;
		EXPECT_FALSE(fs::exists(d / "r.json")) << c.mention;
		EXPECT_FALSE(fs::exists(d / "m.csv")) << c.mention;
	}
}

TEST(RpvMerge, DumpConfigIsAValidIniOfTheEffectiveOptions)
{
	TempDir d;
	writeText(d / "c.ini", "[MERGE]\ncandidates = 17\n[MERGE_MATCH]\nkernel = tukey\n");
	const auto r = merge({"--dump-config", "--config", d / "c.ini", "--min-confidence", "0.7"});
	ASSERT_EQ(r.code, 0) << r.err;
	writeText(d / "dumped.ini", r.out);
	mrpt_rpv::MergeOptions o;
	mrpt::config::CConfigFile ini(d / "dumped.ini");
	o.loadFromConfigFile(ini, "MERGE");
	o.refine.loadFromConfigFile(ini, "MERGE_MATCH");
	EXPECT_EQ(o.candidates, 17);
	EXPECT_DOUBLE_EQ(o.accept_confidence, 0.7);
	EXPECT_EQ(o.refine.kernel, mrpt_rpv::RobustKernel::Tukey);
	EXPECT_NE(r.out.find("[RPV]"), std::string::npos);
}

// --- rpv-match ---------------------------------------------------------------------

TEST(RpvMatch, SimpleMapScansAlignToTheTruth)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeSimpleMap(d / "kf.simplemap.gz", {0.15, -0.1, 0.05});  // stored poses off
	const auto r = match({d / "map.csv", d / "kf.simplemap.gz", "-o", d / "p.csv", "--report", d / "r.json",
		"--picture", d / "p.png", "--config", exactMatchIni(d)});
	ASSERT_EQ(r.code, 0) << r.err;
	const auto rows = csvRows(d / "p.csv");
	const auto truth = truePath();
	ASSERT_EQ(rows.size(), truth.size());
	for (size_t i = 0; i < rows.size(); i++)
	{
		EXPECT_NEAR(rows[i][4], truth[i].x, 2e-3) << "scan " << i;
		EXPECT_NEAR(rows[i][5], truth[i].y, 2e-3) << "scan " << i;
		EXPECT_LT(angleDiffDeg(rows[i][6], truth[i].phi), 0.05) << "scan " << i;
		EXPECT_EQ(rows[i][7], 1) << "scan " << i << " ok";
	}
	const json j = json::parse(slurp(d / "r.json"));
	EXPECT_EQ(j["ok"].get<size_t>(), truth.size());
	EXPECT_EQ(j["degenerate"].get<size_t>(), 0u);
	EXPECT_GT(fs::file_size(d / "p.png"), 1000u);
}

TEST(RpvMatch, OneScanWithAGuess)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeSimpleMap(d / "kf.simplemap");
	const auto t = truePath()[3];
	const auto r = match({d / "map.csv", d / "kf.simplemap", "--index", "3", "--guess", "7.3,6.8,5", "--report",
		d / "r.json", "--config", exactMatchIni(d)});
	ASSERT_EQ(r.code, 0) << r.err;
	const json j = json::parse(slurp(d / "r.json"));
	ASSERT_EQ(j["scans"]["count"].get<size_t>(), 1u);
	EXPECT_NEAR(j["result"]["pose"]["x"].get<double>(), t.x, 2e-3);
	EXPECT_NEAR(j["result"]["pose"]["y"].get<double>(), t.y, 2e-3);
	EXPECT_TRUE(j["result"]["ok"].get<bool>());
}

TEST(RpvMatch, RawlogIsTrackedFromTheInitialPose)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeRawlog(d / "run.rawlog");
	const auto t0 = truePath()[0];
	const auto r = match({d / "map.csv", d / "run.rawlog", "-o", d / "p.csv", "--initial-pose", "2.1,2.4,3",
		"--config", exactMatchIni(d), "-q"});
	ASSERT_EQ(r.code, 0) << r.err;
	const auto rows = csvRows(d / "p.csv");
	const auto truth = truePath();
	ASSERT_EQ(rows.size(), truth.size());
	for (size_t i = 0; i < rows.size(); i++)
	{
		EXPECT_NEAR(rows[i][4], truth[i].x, 2e-3) << "scan " << i;
		EXPECT_NEAR(rows[i][5], truth[i].y, 2e-3) << "scan " << i;
	}
	(void)t0;
}

TEST(RpvMatch, DumpConfig)
{
	TempDir d;
	const auto r = match({"--dump-config", "--config", exactMatchIni(d)});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_NE(r.out.find("[MATCH]"), std::string::npos);
	EXPECT_NE(r.out.find("surface_offset"), std::string::npos);
	writeText(d / "dumped.ini", r.out);
	mrpt_rpv::MatchOptions o;
	mrpt::config::CConfigFile ini(d / "dumped.ini");
	o.loadFromConfigFile(ini, "MATCH");
	EXPECT_EQ(o.surface_offset, 0.0);
}

TEST(RpvMatch, BadInputExits2NamingTheFile)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeSimpleMap(d / "kf.simplemap.gz");
	writeSimpleMap(d / "empty.simplemap.gz", {0, 0, 0}, 0);
	writeText(d / "corrupt.simplemap.gz", "\x1f\x8b garbage, not a simplemap");
	writeRawlog(d / "run.rawlog");
	struct Case
	{
		std::vector<std::string> args;
		std::string mention;
	};
	const std::vector<Case> cases = {
		{{d / "map.csv", d / "missing.simplemap"}, "missing.simplemap: no such file"},
		{{d / "map.csv", d / "empty.simplemap.gz"}, "empty.simplemap.gz: the simplemap holds no keyframes"},
		{{d / "map.csv", d / "corrupt.simplemap.gz"}, "corrupt.simplemap.gz: corrupt"},
		{{d / "map.csv", d / "run.rawlog"}, "--initial-pose"},
		{{d / "map.csv", d / "kf.simplemap.gz", "--index", "50"}, "--index: 50 is out of range"},
		{{d / "map.csv", d / "kf.simplemap.gz", "--guess", "1,2"}, "--guess: '1,2' is not X,Y,PHI"},
		{{d / "nomap.csv", d / "kf.simplemap.gz"}, "nomap.csv: no such file"},
		{{d / "map.csv", d / "scans.txt"}, "scans.txt: unknown input kind"},
	};
	for (const auto& c : cases)
	{
		auto args = c.args;
		args.insert(args.end(), {"-o", d / "p.csv"});
		const auto r = match(args);
		EXPECT_EQ(r.code, 2) << c.mention << ": " << r.err;
		EXPECT_TRUE(mentions(r, c.mention)) << "expected '" << c.mention << "' in: " << r.err;
		EXPECT_FALSE(fs::exists(d / "p.csv")) << c.mention;
	}
}

// --- rpv-localize --------------------------------------------------------------------

namespace
{
/** The building as a grid file (walls drawn through cell centres, free
 * inside its box, unknown outside), for --grid. */
void writeGridOfBuilding(const std::string& path)
{
	mrpt::maps::COccupancyGridMap2D g(-1, 30, -1, 14, 0.05f);
	g.fill(0.5f);
	for (int cy = g.y2idx(0.0); cy <= g.y2idx(12.5); cy++)
		for (int cx = g.x2idx(0.0); cx <= g.x2idx(28.0); cx++) g.setCell(cx, cy, 0.95f);
	for (const auto& s : building())
		for (double t = 0; t <= 1; t += 0.005 / std::max(0.01, s.length()))
			g.setPos(float(s.point1.x + t * (s.point2.x - s.point1.x)), float(s.point1.y + t * (s.point2.y - s.point1.y)), 0.02f);
	mrpt::io::CFileGZOutputStream f(path);
	mrpt::serialization::archiveFrom(f) << g;
}

/** The numeric rows of a CSV (comment and header lines skipped). */
std::vector<std::vector<double>> numericRows(const std::string& path)
{
	std::vector<std::vector<double>> rows;
	std::ifstream f(path);
	for (std::string line; std::getline(f, line);)
	{
		if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
		std::vector<double> r;
		std::stringstream ss(line);
		for (std::string v; std::getline(ss, v, ',');) r.push_back(std::stod(v));
		rows.push_back(r);
	}
	return rows;
}

/** rpv-localize's CSV after the first steps against the true path. */
void expectEndsAtTheTruth(const std::string& csv, double tol)
{
	const auto rows = numericRows(csv);
	const auto truth = truePath();
	ASSERT_EQ(rows.size(), truth.size());
	for (size_t i = 3; i < rows.size(); i++)
	{
		EXPECT_NEAR(rows[i][3], truth[i].x, tol) << "scan " << i;
		EXPECT_NEAR(rows[i][4], truth[i].y, tol) << "scan " << i;
		EXPECT_GT(rows[i][9], 0) << "ess";
	}
}
}  // namespace

TEST(RpvLocalize, TracksARawlogOnEveryKindOfMap)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	mrpt_rpv::io::writeSegmentMapFile(d / "map.segmentmap.gz", mrpt_rpv::CSegmentMap(building()));
	writeGridOfBuilding(d / "grid.gridmap.gz");
	writeRawlog(d / "run.rawlog");
	const std::vector<std::vector<std::string>> maps = {
		{d / "map.csv"}, {d / "map.segmentmap.gz"}, {"--grid", d / "grid.gridmap.gz"}};
	for (const auto& m : maps)
	{
		std::vector<std::string> args = m;
		args.insert(args.end(), {d / "run.rawlog", "--init", "2.2,2.3,4", "--particles", "800", "-o", d / "p.csv"});
		const auto r = localize(args);
		ASSERT_EQ(r.code, 0) << m.back() << ": " << r.err;
		EXPECT_TRUE(mentions(r, "median update")) << r.err;
		expectEndsAtTheTruth(d / "p.csv", 0.15);
	}
}

TEST(RpvLocalize, TheSameSeedGivesTheSameCsv)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeRawlog(d / "run.rawlog");
	std::string first;
	for (const char* out : {"a.csv", "b.csv"})
	{
		const auto r = localize({d / "map.csv", d / "run.rawlog", "--init", "2,2.5,0", "--particles", "300", "-o", d / out, "-q"});
		ASSERT_EQ(r.code, 0) << r.err;
		EXPECT_TRUE(r.err.empty()) << "--quiet: " << r.err;
	}
	// Same poses (the update times differ).
	const auto a = numericRows(d / "a.csv"), b = numericRows(d / "b.csv");
	ASSERT_EQ(a.size(), b.size());
	for (size_t i = 0; i < a.size(); i++)
		for (size_t c = 0; c < 10; c++) EXPECT_EQ(a[i][c], b[i][c]) << "row " << i << " column " << c;
}

TEST(RpvLocalize, DumpConfigIsAValidIniOfTheEffectiveOptions)
{
	TempDir d;
	writeText(d / "c.ini", "[LOCALIZE]\nparticles = 123\n[LIKELIHOOD]\nLF_stdHit = 0.2\n");
	const auto r = localize({"--dump-config", "--config", d / "c.ini"});
	ASSERT_EQ(r.code, 0) << r.err;
	for (const char* s : {"[LOCALIZE]", "[LIKELIHOOD]", "[RPV]", "particles", "LF_stdHit"})
		EXPECT_NE(r.out.find(s), std::string::npos) << s;
	writeText(d / "dumped.ini", r.out);
	mrpt::config::CConfigFile ini(d / "dumped.ini");
	mrpt_rpv::LocalizationOptions o;
	o.loadFromConfigFile(ini, "LOCALIZE");
	EXPECT_EQ(o.particles, 123u);
	mrpt_rpv::SegmentMapLikelihoodOptions l;
	l.loadFromConfigFile(ini, "LIKELIHOOD");
	EXPECT_EQ(l.LF_stdHit, 0.2);
}

TEST(RpvLocalize, BadInputExits2NamingTheProblemAndWritesNothing)
{
	TempDir d;
	writeCsv(d / "map.csv", building());
	writeRawlog(d / "run.rawlog");
	writeSimpleMap(d / "kf.simplemap.gz");
	writeText(d / "bad.ini", "[LOCALIZE]\nparticels = 10\n");
	writeText(d / "range.ini", "[LIKELIHOOD]\nLF_zHit = 2\n");
	writeText(d / "corrupt.segmentmap.gz", "\x1f\x8b not a segment map");
	struct Case
	{
		std::vector<std::string> args;
		std::string mention;
	};
	const std::string rl = d / "run.rawlog";
	const std::vector<Case> cases = {
		{{d / "map.csv", rl}, "--init X,Y,PHI or --global"},
		{{d / "map.csv", rl, "--init", "1,1,0", "--global"}, "--init X,Y,PHI or --global"},
		{{d / "map.csv", rl, "--init", "1,1"}, "--init"},
		{{d / "missing.csv", rl, "--global"}, "missing.csv: no such file"},
		{{d / "map.csv", d / "missing.rawlog", "--global"}, "missing.rawlog"},
		{{d / "map.csv", d / "kf.simplemap.gz", "--global"}, "not a rawlog"},
		{{d / "corrupt.segmentmap.gz", rl, "--global"}, "corrupt.segmentmap.gz"},
		{{d / "map.csv", rl, "--global", "--particles", "0"}, "--particles"},
		{{d / "map.csv", rl, "--global", "--config", d / "bad.ini"}, "particels"},
		{{d / "map.csv", rl, "--global", "--config", d / "range.ini"}, "LF_zHit"},
		{{"--grid", d / "missing.gridmap.gz", rl, "--global"}, "missing.gridmap.gz"},
		{{d / "map.csv"}, "give MAP and RAWLOG"},
	};
	for (const auto& c : cases)
	{
		auto args = c.args;
		args.insert(args.end(), {"-o", d / "p.csv"});
		const auto r = localize(args);
		EXPECT_EQ(r.code, 2) << c.mention << ": " << r.err;
		EXPECT_TRUE(mentions(r, c.mention)) << "expected '" << c.mention << "' in: " << r.err;
		EXPECT_FALSE(fs::exists(d / "p.csv")) << c.mention;
	}
	// An output that is an input, and an output that is not a CSV.
	for (const auto& out : {d / "map.csv", d / "p.txt"})
	{
		const auto r = localize({d / "map.csv", rl, "--global", "-o", out});
		EXPECT_EQ(r.code, 2) << out << ": " << r.err;
	}
	EXPECT_EQ(mrpt_rpv::io::readSegments(d / "map.csv").segments.size(), building().size());
}

// --- rpv-slam-post -----------------------------------------------------------------

TEST(RpvSlamPost, SimpleMapAndRawlogGiveEveryOutput)
{
	TempDir d;
	writeSimpleMap(d / "kf.simplemap.gz");
	writeRawlog(d / "run.rawlog");
	writeText(d / "c.ini", "[GRID]\nresolution = 0.1\n[GRID_INSERTION]\nmaxDistanceInsertion = 12\n[RPV]\nmax_seconds = 5\n");
	const auto r = slamPost({d / "kf.simplemap.gz", d / "run.rawlog", "-o", d / "out", "--config", d / "c.ini"});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_TRUE(mentions(r, "[1/2]") && mentions(r, "[2/2]")) << r.err;
	for (const std::string name : {"kf", "run"})
	{
		for (const char* ext : {".gridmap.gz", ".yaml", ".pgm", ".csv", ".geojson", ".svg", "_path.csv", ".png", ".json"})
			EXPECT_TRUE(fs::exists(d / ("out/" + name + ext))) << name << ext;
		const json j = json::parse(slurp(d / ("out/" + name + ".json")));
		EXPECT_EQ(j["slam_post"]["kind"], name == "kf" ? "simplemap" : "rawlog");
		EXPECT_GE(j["slam_post"]["keyframes"].get<size_t>(), name == "kf" ? truePath().size() : 3u);
		EXPECT_NEAR(j["slam_post"]["grid"]["resolution"].get<double>(), 0.1, 1e-6);
		EXPECT_GT(j["quality"]["f1"].get<double>(), 0.5);
		// The grid reloads both ways, the same size.
		const auto g1 = mrpt_rpv::io::loadMap(d / ("out/" + name + ".gridmap.gz")).grid;
		const auto g2 = mrpt_rpv::io::loadMap(d / ("out/" + name + ".yaml")).grid;
		EXPECT_EQ(g1.getSizeX(), g2.getSizeX());
		EXPECT_EQ(g1.getSizeY(), g2.getSizeY());
		EXPECT_FALSE(mrpt_rpv::io::readSegmentsCsv(d / ("out/" + name + ".csv")).segments.empty());
		EXPECT_NE(slurp(d / ("out/" + name + ".svg")).find("keyframe_path"), std::string::npos);
		// The structure stage ran: the report's counts match the GeoJSON's walls and rooms.
		const json geo = json::parse(slurp(d / ("out/" + name + ".geojson")));
		size_t walls = 0, rooms = 0;
		for (const auto& f : geo["features"])
			walls += f["properties"].value("kind", "") == "wall", rooms += f["properties"].value("kind", "") == "room";
		EXPECT_EQ(walls, j["structure"]["counts"]["chains"].get<size_t>());
		EXPECT_EQ(rooms, j["structure"]["counts"]["rooms"].get<size_t>());
		EXPECT_GE(rooms, 1u) << "the building of the simulated run has rooms";
	}
	// The simplemap's path is its keyframes.
	const auto path = slurp(d / "out/kf_path.csv");
	EXPECT_NE(path.find("\n0,2.000000,2.500000,0.000000"), std::string::npos) << path;
	// The vector map of the simplemap lies on the building's walls.
	const auto segs = mrpt_rpv::io::readSegmentsCsv(d / "out/kf.csv").segments;
	const mrpt_rpv::SegmentIndex walls(building(), 0.5);
	size_t near = 0;
	for (const auto& p : mrpt_rpv::samplePoints(segs, 0.1)) near += walls.nearest(p, 0.15).has_value();
	EXPECT_GT(double(near) / double(mrpt_rpv::samplePoints(segs, 0.1).size()), 0.9);
}

TEST(RpvSlamPost, FormatsAddTheFilesOfOtherTools)
{
	TempDir d;
	writeSimpleMap(d / "kf.simplemap.gz");
	writeText(d / "c.ini", "[GRID]\nresolution = 0.1\n[RPV]\nmax_seconds = 5\n[EXPORT]\nwall_height = 2.75\n");
	const auto r = slamPost({d / "kf.simplemap.gz", "-o", d / "out", "--config", d / "c.ini", "--formats",
		"sdf,.building.yaml,nav2.yaml,route.geojson,dxf"});
	ASSERT_EQ(r.code, 0) << r.err;
	for (const char* ext : {".csv", ".json", ".sdf", ".building.yaml", ".nav2.yaml", ".route.geojson", ".dxf"})
		EXPECT_TRUE(fs::exists(d / (std::string("out/kf") + ext))) << ext;
	EXPECT_NE(slurp(d / "out/kf.sdf").find(" 2.75</size>"), std::string::npos);
	const json route = json::parse(slurp(d / "out/kf.route.geojson"));
	const json report = json::parse(slurp(d / "out/kf.json"));
	size_t nodes = 0;
	for (const auto& f : route["features"]) nodes += f["geometry"]["type"] == "Point";
	EXPECT_EQ(nodes, report["structure"]["counts"]["rooms"].get<size_t>() + report["structure"]["counts"]["doors"].get<size_t>());
	// Unknown, standard or structure-needing formats without the structure: exit 2, nothing written.
	for (const auto& [formats, mention] : std::vector<std::pair<std::string, std::string>>{
			 {"yaml", "unknown output extension"}, {"csv", "'csv' is written anyway"},
			 {"sdf,sdf", "'sdf' is given twice"}, {"route.geojson", "needs the structure stage"},
			 {"../x.sdf", "is not a file extension"}})
	{
		std::vector<std::string> args{d / "kf.simplemap.gz", "-o", d / "bad", "--formats", formats};
		if (formats == "route.geojson") args.push_back("--no-structure");
		const auto b = slamPost(args);
		EXPECT_EQ(b.code, 2) << formats << ": " << b.err;
		EXPECT_TRUE(mentions(b, mention)) << "expected '" << mention << "' in: " << b.err;
		EXPECT_FALSE(fs::exists(d / "bad")) << formats;
	}
}

TEST(RpvSlamPost, BadInputExits2NamingTheFileAndWritesNothing)
{
	TempDir d;
	writeSimpleMap(d / "good.simplemap.gz");
	writeSimpleMap(d / "empty.simplemap.gz", {0, 0, 0}, 0);
	writeText(d / "corrupt.simplemap", "not a simplemap");
	writeText(d / "corrupt.rawlog", "not a rawlog");
	writeRawlog(d / "no_time.rawlog", false);
	writeText(d / "bad_key.ini", "[GRID_INSERTION]\nmaxDistanceInsertio = 3\n");
	writeText(d / "bad_value.ini", "[GRID]\nresolution = fine\n");
	struct Case
	{
		std::vector<std::string> args;
		std::string mention;
	};
	const std::vector<Case> cases = {
		{{d / "missing.simplemap.gz"}, "missing.simplemap.gz: no such file"},
		{{d / "empty.simplemap.gz"}, "empty.simplemap.gz: the simplemap holds no keyframes"},
		{{d / "corrupt.simplemap"}, "corrupt.simplemap: not a readable MRPT simplemap"},
		{{d / "corrupt.rawlog"}, "corrupt.rawlog"},
		{{d / "map.txt"}, "map.txt: unknown input kind"},
		{{d / "no_time.rawlog"}, "no_time.rawlog: MRPT's ICP map builder failed"},
		{{d / "good.simplemap.gz", "--config", d / "bad_key.ini"}, "maxDistanceInsertio: unknown key"},
		{{d / "good.simplemap.gz", "--config", d / "bad_value.ini"}, "resolution: 'fine' is not a finite number"},
		// Batch: the bad second input stops everything before the first is written.
		{{d / "good.simplemap.gz", d / "empty.simplemap.gz"}, "empty.simplemap.gz"},
	};
	for (const auto& c : cases)
	{
		auto args = c.args;
		args.insert(args.end(), {"-o", d / "out"});
		const auto r = slamPost(args);
		EXPECT_EQ(r.code, 2) << c.mention << ": " << r.err;
		EXPECT_TRUE(mentions(r, c.mention)) << "expected '" << c.mention << "' in: " << r.err;
		EXPECT_FALSE(fs::exists(d / "out")) << c.mention;
	}
	// No -o at all is a usage error.
	EXPECT_EQ(slamPost({d / "good.simplemap.gz"}).code, 2);
}
