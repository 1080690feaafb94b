// rpv-bench-matching: the benchmark of issue 6. Scan matching (our
// point-to-segment matcher vs MRPT's CICP) and map merging (our corner voting
// vs MRPT's CGridMapAligner), in one run; Markdown tables on stdout (or
// --out), progress on stderr.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/system/filesystem.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/version.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "benches.h"

namespace
{
std::vector<std::string> splitList(const std::string& s)
{
	std::vector<std::string> out;
	std::stringstream ss(s);
	for (std::string f; std::getline(ss, f, ',');)
		if (!f.empty()) out.push_back(f);
	return out;
}
}  // namespace

int main(int argc, char** argv)
{
	const std::string maps = std::string(RPV_SHARE_DIR) + "/maps/";
	TCLAP::CmdLine cmd("rpv-bench-matching: scan matching vs CICP, map merging vs CGridMapAligner", ' ',
		MRPT_RPV_VERSION_STRING);
	using S = TCLAP::ValueArg<std::string>;
	S what("", "run", "scan | merge | all (default all)", false, "all", "WHAT", cmd);
	S simplemaps("", "simplemaps", "Comma-separated simplemaps.", false,
		maps + "malaga_cs_fac.simplemap.gz," + maps + "localization_demo.simplemap.gz", "LIST", cmd);
	S grid_maps("", "grid-maps", "Folder (or comma-separated files) of grid maps for the self-copy pairs.", false,
		maps, "DIR", cmd);
	TCLAP::ValueArg<int> draws("", "draws", "Perturbations per scan (default 20).", false, 20, "N", cmd);
	TCLAP::ValueArg<int> halves("", "halves-draws", "Random transforms per simplemap (default 3).", false, 3, "N", cmd);
	TCLAP::ValueArg<int> copies("", "copy-draws", "Random transforms per grid map (default 1).", false, 1, "N", cmd);
	TCLAP::ValueArg<double> max_shift("", "max-shift", "Scan bench: perturbation up to this, metres (default 0.5).", false, 0.5, "M", cmd);
	TCLAP::ValueArg<double> max_rot("", "max-rot", "Scan bench: perturbation up to this, degrees (default 10).", false, 10, "DEG", cmd);
	TCLAP::ValueArg<uint64_t> seed("", "seed", "Seed (default 1).", false, 1, "N", cmd);
	TCLAP::ValueArg<double> max_cells("", "max-aligner-cells", "Skip CGridMapAligner above this many cells (0: never).", false, 0, "N", cmd);
	S config("", "config", "INI with [MATCH] and [MERGE] sections.", false, "", "FILE", cmd);
	S out("", "out", "Write the Markdown here (default stdout).", false, "", "FILE.md", cmd);
	S pictures("", "pictures", "Folder for PNG pictures of some alignments.", false, "", "DIR", cmd);
	if (!cmd.parse(argc, argv)) return 1;
	try
	{
		rpv_bench::ScanBenchConfig sc;
		rpv_bench::MergeBenchConfig mc;
		sc.simplemaps = mc.simplemaps = splitList(simplemaps.getValue());
		sc.draws = draws.getValue();
		sc.max_shift_m = max_shift.getValue();
		sc.max_rot_deg = max_rot.getValue();
		sc.seed = mc.seed = seed.getValue();
		mc.halves_draws = halves.getValue();
		mc.copy_draws = copies.getValue();
		mc.max_aligner_cells = max_cells.getValue();
		sc.picture_dir = mc.picture_dir = pictures.getValue();
		if (!pictures.getValue().empty()) mrpt::system::createDirectory(pictures.getValue());
		if (config.isSet())
		{
			mrpt::config::CConfigFile ini(config.getValue());
			sc.match.loadFromConfigFile(ini, "MATCH");
			mc.merge.loadFromConfigFile(ini, "MERGE");
			mc.merge.refine.loadFromConfigFile(ini, "MERGE_REFINE");
		}
		auto gm = splitList(grid_maps.getValue());
		if (gm.size() == 1 && mrpt::system::directoryExists(gm[0])) gm = mrpt_rpv::io::expandInputs(gm, false);
		mc.grid_maps = gm;
		std::ostringstream md;
		md << "# rpv-bench-matching " << MRPT_RPV_VERSION_STRING << "\n\n";
		if (what.getValue() != "merge") rpv_bench::runScanBench(sc, md);
		if (what.getValue() != "scan") rpv_bench::runMergeBench(mc, md);
		if (out.getValue().empty())
			std::cout << md.str();
		else
			std::ofstream(out.getValue()) << md.str();
		return 0;
	}
	catch (const std::exception& e)
	{
		std::cerr << "rpv-bench-matching: " << e.what() << "\n";
		return 1;
	}
}
