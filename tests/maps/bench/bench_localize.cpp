// rpv-bench-localize (issue 15): MRPT's particle filter on the vector map
// (CSegmentMap) against the same filter on the grid, in the same run:
// - real: MRPT's localization_demo.rawlog on its grid, the grid filter's
//   path as the reference (no ground truth), global start and tracking;
// - synthetic: plans of tests/bench/synth with the true path, the scans
//   simulated on the plan and odometry with noise.
// Markdown on stdout; time ratios vector/grid from interleaved runs.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/filesystem.h>
#include <mrpt_rpv/io/keyframes.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/segment_map_file.h>
#include <mrpt_rpv/maps/CSegmentMap.h>
#include <mrpt_rpv/maps/localization.h>
#include <mrpt_rpv/vectorize.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "synth.h"

namespace
{
using mrpt::math::TPose2D;
using mrpt_rpv::CSegmentMap;

struct Run
{
	std::vector<mrpt_rpv::LocalizationEstimate> est;
	std::vector<double> ms;
};

struct Input
{
	std::string name;
	mrpt::maps::COccupancyGridMap2D grid;
	std::vector<mrpt::math::TSegment2D> segments;
	std::vector<TPose2D> odometry;	// per step, since the previous one
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
	std::vector<TPose2D> truth;	 // empty for real data
	/** Where the global starts spread the particles (x0, x1, y0, y1): the
	 * grid's extent, or MRPT's own init_PDF area for its demo. */
	std::array<double, 4> area{{0, 0, 0, 0}};
};

mrpt::maps::CMetricMap::ConstPtr gridMap(const Input& in, const mrpt_rpv::SegmentMapLikelihoodOptions& lik)
{
	auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(in.grid);
	auto& L = g->likelihoodOptions;
	L.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
	L.LF_stdHit = float(lik.LF_stdHit), L.LF_zHit = float(lik.LF_zHit), L.LF_zRandom = float(lik.LF_zRandom);
	L.LF_maxRange = float(lik.LF_maxRange), L.LF_decimation = lik.LF_decimation;
	L.LF_maxCorrsDistance = float(lik.LF_maxCorrsDistance);
	return g;
}

Run runFilter(mrpt::maps::CMetricMap::ConstPtr map, const Input& in, const mrpt_rpv::LocalizationOptions& o,
	const TPose2D* init, size_t first)
{
	mrpt_rpv::ParticleLocalizer loc(map, o);
	if (init)
		loc.initAround(*init);
	else
		loc.initUniform(in.area[0], in.area[1], in.area[2], in.area[3]);
	Run r;
	for (size_t k = first; k < in.scans.size(); k++)
	{
		const auto t0 = std::chrono::steady_clock::now();
		r.est.push_back(loc.step(k == first ? TPose2D{0, 0, 0} : in.odometry[k], in.scans[k]));
		r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
	}
	return r;
}

double median(std::vector<double> v)
{
	if (v.empty()) return 0;
	std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
	return v[v.size() / 2];
}

struct Score
{
	double mean_pos = 0, mean_deg = 0, within = 0;	// within 0.2 m and 3 deg
	int converged_at = -1;	// first step from which every step is within
};

/** The path `r` against `ref` (poses, from step `from` of r). */
Score score(const Run& r, const std::vector<TPose2D>& ref, size_t offset)
{
	Score s;
	size_t n = 0, in = 0;
	int last_bad = -1;
	for (size_t k = 0; k < r.est.size() && k + offset < ref.size(); k++)
	{
		const auto& p = r.est[k].mean;
		const auto& q = ref[k + offset];
		const double e = std::hypot(p.x - q.x, p.y - q.y), a = std::abs(mrpt::RAD2DEG(mrpt::math::wrapToPi(p.phi - q.phi)));
		s.mean_pos += e, s.mean_deg += a, n++;
		const bool ok = e < 0.2 && a < 3;
		in += ok;
		if (!ok) last_bad = int(k);
	}
	if (n) s.mean_pos /= double(n), s.mean_deg /= double(n), s.within = double(in) / double(n);
	s.converged_at = last_bad + 1 < int(n) ? last_bad + 1 : -1;
	return s;
}

std::vector<TPose2D> meansOf(const Run& r)
{
	std::vector<TPose2D> p;
	for (const auto& e : r.est) p.push_back(e.mean);
	return p;
}

Input realInput(const std::string& grid_path, const std::string& rawlog_path)
{
	Input in;
	in.name = mrpt::system::extractFileName(rawlog_path);
	in.grid = mrpt_rpv::io::loadMap(grid_path, {}).grid;
	// MRPT's pf-localization demo (config_files/pf-localization/
	// localization_demo.ini): init_PDF_min/max_x -10..10, y -15..-5.
	in.area = {{-10, 10, -15, -5}};
	mrpt::obs::CRawlog rl;
	if (!rl.loadFromRawLogFile(rawlog_path)) throw std::runtime_error("cannot read " + rawlog_path);
	for (const auto& rec : mrpt_rpv::io::rawlogScans(rl))
	{
		in.scans.push_back(rec.scan);
		in.odometry.push_back(rec.odometry);
	}
	return in;
}

/** A synthetic plan: the map as the robot built it, and a localization run
 * along the same route with fresh scans (simulated on the plan's fine
 * raster) and odometry noise. */
Input synthInput(rpv_synth::PlanKind kind, uint64_t seed)
{
	rpv_synth::SimOptions so;
	so.seed = seed;
	so.fov_deg = 270;
	const auto sm = rpv_synth::generate(kind, so);
	Input in;
	in.name = rpv_synth::toString(kind) + "_s" + std::to_string(seed);
	in.grid = sm.grid;
	in.area = {{in.grid.getXMin(), in.grid.getXMax(), in.grid.getYMin(), in.grid.getYMax()}};
	const auto fine = rpv_synth::rasterizePlan(sm.plan, so.resolution / 4);
	auto& rng = mrpt::random::getRandomGenerator();
	rng.randomize(uint32_t(seed) * 7 + 1);
	for (size_t k = 0; k < sm.true_poses.size(); k++)
	{
		const TPose2D& p = sm.true_poses[k];
		mrpt::obs::CObservation2DRangeScan scan;
		scan.aperture = float(mrpt::DEG2RAD(so.fov_deg));
		scan.maxRange = float(so.max_range);
		scan.rightToLeft = true;
		fine.laserScanSimulator(scan, mrpt::poses::CPose2D(p), 0.5f, size_t(so.n_rays), float(so.range_noise));
		in.scans.push_back(std::make_shared<mrpt::obs::CObservation2DRangeScan>(scan));
		in.truth.push_back(p);
		TPose2D inc{0, 0, 0};
		if (k > 0)
		{
			const auto d = mrpt::poses::CPose2D(p) - mrpt::poses::CPose2D(sm.true_poses[k - 1]);
			const double len = std::hypot(d.x(), d.y());
			inc = {d.x() + rng.drawGaussian1D(0, 0.02 * len + 0.005), d.y() + rng.drawGaussian1D(0, 0.02 * len + 0.005),
				d.phi() + rng.drawGaussian1D(0, 0.01 + 0.02 * std::abs(d.phi()))};
		}
		in.odometry.push_back(inc);
	}
	return in;
}

size_t gzBytes(const mrpt::serialization::CSerializable& o)
{
	const auto path = std::filesystem::temp_directory_path() / ("rpv_bench_localize_" + std::to_string(::getpid()) + ".gz");
	{
		mrpt::io::CFileGZOutputStream f(path.string());
		mrpt::serialization::archiveFrom(f) << o;
	}
	const size_t n = size_t(std::filesystem::file_size(path));
	std::filesystem::remove(path);
	return n;
}

struct Totals
{
	double vec_ms = 0, grid_ms = 0;
	std::vector<double> ratios;
};

void benchInput(Input& in, int seeds, uint32_t global_particles, uint32_t track_particles, std::ostream& md, Totals& tot)
{
	double vec_ms = 0;
	{
		const auto t0 = std::chrono::steady_clock::now();
		in.segments = mrpt_rpv::vectorize(in.grid, {}).segments;
		vec_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
	}
	auto seg = std::make_shared<CSegmentMap>(in.segments);
	const auto grid = gridMap(in, seg->likelihoodOptions);
	const bool real = in.truth.empty();
	md << "\n### " << in.name << " (" << in.scans.size() << " scans, grid " << in.grid.getSizeX() << "x"
	   << in.grid.getSizeY() << ", " << in.segments.size() << " segments, vectorized in " << std::fixed
	   << std::setprecision(0) << vec_ms << " ms)\n\n"
	   << "| start | map | particles | mean error m | mean error deg | steps within 0.2 m / 3 deg | converged at step | median update ms |\n"
	   << "|---|---|---|---|---|---|---|---|\n";
	for (const bool global : {true, false})
	{
		std::array<Score, 2> sum{};
		std::array<double, 2> conv_sum{};
		std::array<std::vector<double>, 2> times;
		int conv_fail[2] = {0, 0};
		const uint32_t particles = global ? global_particles : track_particles;
		for (int seed = 1; seed <= seeds; seed++)
		{
			mrpt_rpv::LocalizationOptions o;
			o.particles = particles;
			o.seed = uint64_t(seed);
			// Real data: the grid filter's global run is the reference; the
			// tracking runs start where it has converged (its first step
			// with sigma_xy < 0.1 m), 0.3 m and 5 deg off.
			std::vector<TPose2D> ref = in.truth;
			size_t first = 0;
			if (real)
			{
				mrpt_rpv::LocalizationOptions ro = o;
				ro.particles = global_particles;
				ro.seed = 1000 + uint64_t(seed);  // not the seed of the runs it judges
				const Run r = runFilter(grid, in, ro, nullptr, 0);
				ref = meansOf(r);
				if (!global)
					while (first + 1 < r.est.size() &&
						   std::sqrt(r.est[first].covariance(0, 0) + r.est[first].covariance(1, 1)) > 0.1)
						first++;
			}
			const TPose2D start = (mrpt::poses::CPose2D(ref[first]) + mrpt::poses::CPose2D(0.3, 0, mrpt::DEG2RAD(5))).asTPose();
			for (int which = 0; which < 2; which++)	 // 0 vector, 1 grid, interleaved
			{
				const Run r = runFilter(which == 0 ? mrpt::maps::CMetricMap::ConstPtr(seg) : grid, in, o,
					global ? nullptr : &start, first);
				const Score s = score(r, ref, first);
				sum[which].mean_pos += s.mean_pos / seeds, sum[which].mean_deg += s.mean_deg / seeds;
				sum[which].within += s.within / seeds;
				if (s.converged_at < 0)
					conv_fail[which]++;
				else
					conv_sum[which] += s.converged_at;
				times[which].push_back(median(r.ms));
			}
			tot.ratios.push_back(times[0].back() / times[1].back());
			tot.vec_ms += times[0].back(), tot.grid_ms += times[1].back();
		}
		for (int which = 0; which < 2; which++)
		{
			const int ok = seeds - conv_fail[which];
			md << "| " << (global ? "global" : "tracking") << " | " << (which == 0 ? "vector (CSegmentMap)" : "grid")
			   << " | " << particles << " | " << std::setprecision(3) << sum[which].mean_pos << " | " << std::setprecision(2)
			   << sum[which].mean_deg << " | " << std::setprecision(1) << 100 * sum[which].within << " % | "
			   << (ok ? std::to_string(int(std::lround(conv_sum[which] / ok))) : std::string("-")) << " (" << ok << "/" << seeds
			   << " runs) | " << std::setprecision(1) << median(times[which]) << " |\n";
		}
	}
	seg->computeLikelihoodField(*in.scans[0]->buildAuxPointsMap<mrpt::maps::CPointsMap>(), {});  // index built
	const size_t cells = size_t(in.grid.getSizeX()) * in.grid.getSizeY();
	md << "\nReference: " << (real ? "the grid filter's global run (another seed, the global particle count)" : "the true path")
	   << ". Memory: vector map " << seg->memoryBytes() << " B with its likelihood index (segments alone "
	   << in.segments.size() * sizeof(mrpt::math::TSegment2D) << " B), grid " << cells << " B of cells + "
	   << cells * sizeof(double) << " B of MRPT's likelihood cache; on disk (gzip) " << gzBytes(*seg) << " B vs "
	   << gzBytes(in.grid) << " B.\n";
}
}  // namespace

int main(int argc, char** argv)
{
	TCLAP::CmdLine cmd("rpv-bench-localize: MRPT's particle filter on CSegmentMap vs on the grid", ' ', "0.1");
	TCLAP::ValueArg<std::string> grid("", "grid", "Grid of the real run.", false, std::string(RPV_SHARE_DIR) + "/maps/localization_demo.gridmap.gz", "FILE", cmd);
	TCLAP::ValueArg<std::string> rawlog("", "rawlog", "Rawlog of the real run.", false, "/usr/share/mrpt/datasets/localization_demo.rawlog", "FILE", cmd);
	TCLAP::ValueArg<std::string> kinds("", "synthetic", "Comma-separated synthetic plan kinds (office,hall,clutter,...).", false, "office,hall,clutter", "LIST", cmd);
	TCLAP::ValueArg<int> seeds("", "seeds", "Filter seeds per case (default 3).", false, 3, "N", cmd);
	TCLAP::ValueArg<unsigned> global("", "global-particles", "Particles of the global starts (default 20000).", false, 20000, "N", cmd);
	TCLAP::ValueArg<unsigned> track("", "track-particles", "Particles of the tracking starts (default 2000).", false, 2000, "N", cmd);
	cmd.parse(argc, argv);
	std::ostringstream md;
	md << "## Particle-filter localization: CSegmentMap vs the grid (same filter, same seeds)\n";
	Totals tot;
	if (!rawlog.getValue().empty())
	{
		auto in = realInput(grid.getValue(), rawlog.getValue());
		benchInput(in, seeds.getValue(), global.getValue(), track.getValue(), md, tot);
		std::cerr << "done: " << in.name << "\n";
	}
	std::stringstream ks(kinds.getValue());
	for (std::string k; std::getline(ks, k, ',');)
	{
		if (k.empty()) continue;
		auto in = synthInput(rpv_synth::planKindFromString(k), 1);
		benchInput(in, seeds.getValue(), global.getValue(), track.getValue(), md, tot);
		std::cerr << "done: " << in.name << "\n";
	}
	md << "\nUpdate time, vector / grid, median of the per-run ratios (interleaved runs): " << std::setprecision(2)
	   << median(tot.ratios) << " (" << tot.ratios.size() << " runs).\n";
	std::cout << md.str();
	return 0;
}
