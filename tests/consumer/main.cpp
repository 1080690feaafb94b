// The public API exactly as documented in the README.
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/vectorize.h>
#include <mrpt_rpv/version.h>

#include <iostream>

int main()
{
	mrpt::maps::COccupancyGridMap2D grid(0, 4, 0, 3, 0.05f);
	grid.fill(1.0f);  // free
	for (int x = 10; x < 70; x++) grid.setCell(x, 30, 0.0f);  // one wall

	mrpt::config::CConfigFileMemory ini("[RPV]\nline_penalty = 1\nmax_generations = 300\n");
	mrpt_rpv::Options opts;
	opts.loadFromConfigFile(ini, "RPV");
	int calls = 0;
	const mrpt_rpv::Result r = mrpt_rpv::vectorize(grid, opts, [&](const mrpt_rpv::Progress& p) {
		calls++;
		return p.generation < 1000;
	});
	const mrpt_rpv::Quality q = mrpt_rpv::evaluateQuality(grid, r.segments);
	std::cout << "mrpt_rpv " << MRPT_RPV_VERSION_STRING << ": " << r.summary() << ", F1 " << q.f1 << "\n";
	return (r.generations > 0 && calls >= 1 && !r.segments.empty() && q.f1 > 0.9) ? 0 : 1;
}
