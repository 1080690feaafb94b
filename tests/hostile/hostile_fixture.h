// The fixture of the hostile suite: a temporary folder per test and the
// generated inputs the tests share (the office as a vector map, simplemap,
// rawlog, grid, image and ROS YAML), plus shorthands for runs.
#pragma once

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "hostile_inputs.h"
#include "hostile_util.h"

namespace hostile
{
/** Words of a message about a damaged or lying MRPT file. */
inline const std::vector<std::string> kDamaged = {"corrupt", "damaged", "truncated", "invalid", "length", "count",
	"size", "crc", "checksum", "too large", "implausible", "not a readable", "cut"};
/** Words of a message refusing to write over an input. */
inline const std::vector<std::string> kIsInput = {"input", "overwrite", "same file", "would replace"};
/** Words of a message about a path that is not a regular file. */
inline const std::vector<std::string> kNotRegular = {"regular file", "fifo", "pipe", "directory", "device",
	"not a file", "special file"};

/** MRPT's icp-slam_demo_classic.ini, the values rpv-slam-post uses by default:
 * a complete --icp-config. */
inline const std::string kIcpIni = R"([ICP]
maxIterations = 80
minAbsStep_trans = 1e-6
minAbsStep_rot = 1e-6
thresholdDist = 0.3
thresholdAng_DEG = 5
ALFA = 0.8
smallestThresholdDist = 0.05
onlyClosestCorrespondences = true
onlyUniqueRobust = true
ICP_algorithm = icpClassic
corresponding_points_decimation = 5

[MappingApplication]
localizationLinDistance = 0.2
localizationAngDistance = 5
insertionLinDistance = 1.2
insertionAngDistance = 45.0
minICPgoodnessToAccept = 0.40
matchAgainstTheGrid = 0
occupancyGrid_count = 0
gasGrid_count = 0
landmarksMap_count = 0
beaconMap_count = 0
pointsMap_count = 1
likelihoodMapSelection = -1

[MappingApplication_pointsMap_00_insertOpts]
minDistBetweenLaserPoints = 0.05
fuseWithExisting = false
isPlanarMap = 1
)";

/** kIcpIni with the line `from` replaced by `to` (several lines allowed). */
inline std::string icpIniWith(const std::string& from, const std::string& to)
{
	std::string t = kIcpIni;
	const auto at = t.find(from + "\n");
	if (at == std::string::npos) throw std::runtime_error("no line " + from + " in kIcpIni");
	return t.replace(at, from.size(), to);
}

class Hostile : public ::testing::Test
{
   protected:
	TempDir tmp;

	/** Writes `bytes` as tmp/name; returns the path. */
	std::string file(const std::string& name, const std::string& bytes) const
	{
		const std::string p = tmp / name;
		fs::create_directories(fs::path(p).parent_path());
		writeBytes(p, bytes);
		return p;
	}
	std::string fifo(const std::string& name) const
	{
		const std::string p = tmp / name;
		fs::create_directories(fs::path(p).parent_path());
		if (mkfifo(p.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed: " + p);
		return p;
	}
	std::string officeCsv(const std::string& name = "office.csv") const { return file(name, segmentsCsv(officeWalls())); }
	std::string movedCsv(const std::string& name = "moved.csv") const
	{
		return file(name, segmentsCsv(moved(officeWalls(), 1.0, -0.5, 0.35)));
	}
	std::string officeSimplemap(const std::string& name = "office.simplemap.gz", const ScanSpec& s = {}) const
	{
		return file(name, gzip(simplemapBytes(makeSimpleMap(12, s))));
	}
	std::string officeRawlog(const std::string& name = "office.rawlog", size_t steps = 40) const
	{
		return file(name, rawlogBytes(makeRawlog(steps)));
	}
	std::string officePng(const std::string& name = "office.png") const
	{
		const std::string p = tmp / name;
		fs::create_directories(fs::path(p).parent_path());
		writeImage(p, officeImage());
		return p;
	}
	/** A ROS YAML naming `image` (written next to it as the office). */
	std::string officeYaml(const std::string& name = "office.yaml", const std::string& image = "office.png") const
	{
		officePng((fs::path(name).parent_path() / image).string());
		return file(name, rosYaml(image));
	}
	std::string outDir(const std::string& name = "out") const { return tmp / name; }
	/** startupSeconds(app), measured once per test. */
	double ready(App app)
	{
		auto& s = m_ready[size_t(app)];
		if (s < 0) s = startupSeconds(app);
		return s;
	}

   private:
	double m_ready[5] = {-1, -1, -1, -1, -1};
};

/** Seconds a dense map's fixed work (loading, evidence, greedy covers, the
 * final score: what max_seconds does not bound) may take beyond max_seconds
 * + 1 s and start-up in the timed tests, on a shared, loaded machine (idle:
 * under 1 s; the defects they catch ran for minutes). */
inline constexpr double kDenseMapSlack = 4.0;

/** A run of `app` with `a`, killed after `timeout_s`. */
inline Launch with(App app, std::vector<std::string> a, double timeout_s = 10, uint64_t max_memory = 2 * kGiB)
{
	Launch r;
	r.app = app;
	r.args = std::move(a);
	r.timeout_s = timeout_s;
	r.max_memory = max_memory;
	return r;
}

/** The same run with a signal sent `at_s` after its start. */
inline Launch signalled(Launch r, int sig, double at_s)
{
	r.signal = sig;
	r.signal_at_s = at_s;
	return r;
}

/** The file parses as JSON (nlohmann rejects invalid UTF-8 in strings). */
inline ::testing::AssertionResult parsesAsJson(const std::string& path, nlohmann::json* out = nullptr)
{
	if (!fs::exists(path)) return ::testing::AssertionFailure() << path << " was not written";
	try
	{
		auto j = nlohmann::json::parse(readBytes(path));
		if (out) *out = j;
		return ::testing::AssertionSuccess();
	}
	catch (const std::exception& e)
	{
		return ::testing::AssertionFailure() << path << " is not valid JSON: " << e.what();
	}
}

/** Reads `path` as a JSON object into `j`; a failure (and false) if it is
 * absent, not JSON or not an object. */
inline bool readJson(const std::string& path, nlohmann::json& j)
{
	const auto r = parsesAsJson(path, &j);
	EXPECT_TRUE(r);
	if (r && !j.is_object()) ADD_FAILURE() << path << " is not a JSON object";
	return r && j.is_object();
}

/** One run and what its bad-input message must hold. */
struct Case
{
	Launch run;
	std::string name;  //!< the file or flag the message names
	std::vector<std::string> words;	 //!< any of these (none: any problem)
};

/** Runs the cases (`parallel` at a time) and checks each against badInput(). */
inline std::vector<Outcome> expectBadInput(const std::vector<Case>& cases, size_t parallel = 4)
{
	std::vector<Launch> runs;
	for (const auto& c : cases) runs.push_back(c.run);
	const auto out = runAll(runs, parallel);
	for (size_t i = 0; i < out.size(); i++) EXPECT_TRUE(badInput(out[i], cases[i].name, cases[i].words));
	return out;
}

/** Data lines of a CSV (not comments, not the header), or -1 if absent. */
inline long csvRows(const std::string& path)
{
	if (!fs::exists(path)) return -1;
	std::stringstream ss(readBytes(path));
	long n = 0;
	bool header = false;
	for (std::string l; std::getline(ss, l);)
	{
		if (l.empty() || l[0] == '#') continue;
		if (!header)
		{
			header = true;
			continue;
		}
		n++;
	}
	return n;
}

/** A vector-map CSV as rpv-convert writes it: a header x1,y1,x2,y2 and
 * lines of 4 numbers. */
inline ::testing::AssertionResult isSegmentCsv(const std::string& path)
{
	if (!fs::exists(path)) return ::testing::AssertionFailure() << path << " was not written";
	const std::string t = readBytes(path);
	if (!contains(t, "x1,y1,x2,y2\n")) return ::testing::AssertionFailure() << path << " has no x1,y1,x2,y2 header";
	if (t.empty() || t.back() != '\n') return ::testing::AssertionFailure() << path << " does not end with a newline";
	return ::testing::AssertionSuccess();
}

}  // namespace hostile
