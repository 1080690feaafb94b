// Loads a map, vectorizes it and writes a CSV, as a user of mrpt_rpv::io.
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/vectorize.h>

#include <iostream>

int main(int argc, char** argv)
{
	if (argc != 3) return 2;
	const auto map = mrpt_rpv::io::loadMap(argv[1]);
	mrpt_rpv::Options opts;
	opts.max_generations = 100;
	const auto r = mrpt_rpv::vectorize(map.grid, opts);
	mrpt_rpv::io::ExportData d;
	d.grid = &map.grid;
	d.map = &map.info;
	d.segments = r.segments;
	d.options = &opts;
	d.result = &r;
	mrpt_rpv::io::writeOutput(argv[2], d);
	const auto back = mrpt_rpv::io::readSegments(argv[2]);
	std::cout << r.summary() << "; read back " << back.segments.size() << "\n";
	return back.segments.size() == r.segments.size() && !r.segments.empty() ? 0 : 1;
}
