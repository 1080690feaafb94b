// rpv-synth: writes synthetic occupancy grid maps with ground-truth walls.
//   rpv-synth --out DIR [--kinds office,hall,...] [--seed 1] [--count 1] ...
// For each map NAME = KIND_sSEED: NAME.gridmap.gz, NAME.yaml + NAME.pgm,
// NAME.gt.csv, NAME.poses.csv (and NAME.preview.png with --preview).
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/core/exceptions.h>
#include <mrpt/system/CTicTac.h>
#include <mrpt_rpv/version.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "synth.h"

namespace
{
std::vector<rpv_synth::PlanKind> parseKinds(const std::string& list)
{
	if (list == "all") return rpv_synth::allPlanKinds();
	std::vector<rpv_synth::PlanKind> out;
	std::stringstream ss(list);
	for (std::string k; std::getline(ss, k, ',');)
		if (!k.empty()) out.push_back(rpv_synth::planKindFromString(k));
	return out;
}

/** TCLAP's parse() returns false both for --help/--version and on errors. */
bool askedForHelp(int argc, char** argv)
{
	for (int i = 1; i < argc; i++)
	{
		const std::string a = argv[i];
		if (a == "-h" || a == "--help" || a == "--version") return true;
	}
	return false;
}

double totalLength(const std::vector<mrpt::math::TSegment2D>& segs)
{
	double L = 0;
	for (const auto& s : segs) L += s.length();
	return L;
}

int run(int argc, char** argv)
{
	TCLAP::CmdLine cmd("rpv-synth: synthetic SLAM-like grid maps with ground-truth walls", ' ', MRPT_RPV_VERSION_STRING);
	TCLAP::ValueArg<std::string> out("o", "out", "Output folder", true, "", "DIR", cmd);
	TCLAP::ValueArg<std::string> kinds("k", "kinds", "Comma-separated plan kinds: office,hall,rotated,corridor,warehouse,clutter or all", false, "all", "LIST", cmd);
	TCLAP::ValueArg<uint64_t> seed("s", "seed", "First seed", false, 1, "N", cmd);
	TCLAP::ValueArg<int> count("n", "count", "Maps per kind (seeds seed .. seed+count-1)", false, 1, "N", cmd);
	rpv_synth::SimOptions d;
	TCLAP::ValueArg<double> res("", "resolution", "Cell size, m", false, d.resolution, "M", cmd);
	TCLAP::ValueArg<double> drift_xy("", "drift-xy", "Pose error sigma per axis, m (0 = no drift)", false, d.drift_xy, "M", cmd);
	TCLAP::ValueArg<double> drift_phi("", "drift-phi", "Pose error sigma of the heading, deg", false, d.drift_phi_deg, "DEG", cmd);
	TCLAP::ValueArg<double> drift_len("", "drift-length", "Travel over which the pose error decorrelates, m", false, d.drift_length, "M", cmd);
	TCLAP::ValueArg<double> range_noise("", "range-noise", "Range noise sigma, m", false, d.range_noise, "M", cmd);
	TCLAP::ValueArg<double> angle_noise("", "angle-noise", "Bearing noise sigma, deg", false, d.angle_noise_deg, "DEG", cmd);
	TCLAP::ValueArg<double> max_range("", "max-range", "Laser maximum range, m", false, d.max_range, "M", cmd);
	TCLAP::ValueArg<int> rays("", "rays", "Rays per scan", false, d.n_rays, "N", cmd);
	TCLAP::ValueArg<double> fov("", "fov", "Field of view, deg", false, d.fov_deg, "DEG", cmd);
	TCLAP::ValueArg<double> spacing("", "scan-spacing", "Travel between scans, m", false, d.scan_spacing, "M", cmd);
	TCLAP::ValueArg<double> p_no_echo("", "p-no-echo", "Per-ray probability of no echo", false, d.p_no_echo, "P", cmd);
	TCLAP::ValueArg<double> p_spurious("", "p-spurious", "Per-ray probability of a spurious short echo", false, d.p_spurious, "P", cmd);
	TCLAP::ValueArg<double> p_through("", "p-through", "Per-ray probability of passing through a wall", false, d.p_through, "P", cmd);
	TCLAP::SwitchArg preview("", "preview", "Also write NAME.preview.png (ground truth in red, route in blue)", cmd, false);
	TCLAP::ValueArg<int> preview_scale("", "preview-scale", "Pixels per cell of the preview", false, 1, "N", cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "No per-map report", cmd, false);
	if (!cmd.parse(argc, argv)) return askedForHelp(argc, argv) ? 0 : 2;

	rpv_synth::SimOptions o;
	o.resolution = res.getValue();
	o.drift_xy = drift_xy.getValue();
	o.drift_phi_deg = drift_phi.getValue();
	o.drift_length = drift_len.getValue();
	o.range_noise = range_noise.getValue();
	o.angle_noise_deg = angle_noise.getValue();
	o.max_range = max_range.getValue();
	o.n_rays = rays.getValue();
	o.fov_deg = fov.getValue();
	o.scan_spacing = spacing.getValue();
	o.p_no_echo = p_no_echo.getValue();
	o.p_spurious = p_spurious.getValue();
	o.p_through = p_through.getValue();
	std::vector<rpv_synth::PlanKind> plan_kinds;
	try
	{
		o.validate();
		plan_kinds = parseKinds(kinds.getValue());
		if (count.getValue() < 1) throw std::invalid_argument("count: must be >= 1");
	}
	catch (const std::invalid_argument& e)
	{
		std::cerr << "rpv-synth: " << e.what() << "\n";
		return 2;
	}

	for (rpv_synth::PlanKind kind : plan_kinds)
		for (int i = 0; i < count.getValue(); i++)
		{
			o.seed = seed.getValue() + uint64_t(i);
			const std::string name = rpv_synth::toString(kind) + "_s" + std::to_string(o.seed);
			mrpt::system::CTicTac tic;
			const rpv_synth::SynthMap m = rpv_synth::generate(kind, o);
			rpv_synth::writeSynthMap(m, out.getValue(), name);
			if (preview.getValue())
			{
				const std::string png = (std::filesystem::path(out.getValue()) / (name + ".preview.png")).string();
				rpv_synth::savePreview(m.grid, m.ground_truth, m.true_poses, png, preview_scale.getValue());
			}
			if (!quiet.getValue())
				std::printf(
					"%-16s %4u x %4u cells, %4zu scans, %4zu gt segments (%.1f m of %.1f m planned), %.1f s\n",
					name.c_str(), m.grid.getSizeX(), m.grid.getSizeY(), m.true_poses.size(), m.ground_truth.size(),
					totalLength(m.ground_truth), totalLength(rpv_synth::planSegments(m.plan)), tic.Tac());
		}
	return 0;
}
}  // namespace

int main(int argc, char** argv)
{
	try
	{
		return run(argc, argv);
	}
	catch (const std::exception& e)
	{
		std::cerr << "rpv-synth: " << mrpt::exception_to_str(e) << "\n";
		return 1;
	}
}
