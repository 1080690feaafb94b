// Planning outputs, folders of maps, options files, progress, convert().
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/progress_printer.h>
#include <mrpt_rpv/io/segments_io.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.h"
#include "test_util.h"

using namespace mrpt_rpv::io;
using rpv_io_test::TempDir;

TEST(Convert, FolderGivesYamlsAndGridmapsOnce)
{
	TempDir d;
	cv::imwrite(d / "a.pgm", cv::Mat(4, 4, CV_8UC1, cv::Scalar(254)));
	rpv_io_test::writeFile(d / "a.yaml", "image: a.pgm\nresolution: 0.05\n");
	rpv_io_test::writeFile(d / "b.gridmap.gz", "x");
	cv::imwrite(d / "c.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(254)));
	rpv_io_test::writeFile(d / "README.md", "x");
	std::vector<std::string> notes;
	auto names = [](const std::vector<std::string>& v) {
		std::vector<std::string> n;
		for (const auto& p : v) n.push_back(std::filesystem::path(p).filename().string());
		return n;
	};
	EXPECT_EQ(names(expandInputs({d.path()}, false, &notes)), (std::vector<std::string>{"a.yaml", "b.gridmap.gz"}));
	ASSERT_EQ(notes.size(), 1u);
	EXPECT_NE(notes[0].find("c.png"), std::string::npos);
	EXPECT_EQ(names(expandInputs({d.path()}, true)), (std::vector<std::string>{"a.yaml", "b.gridmap.gz", "c.png"}));
	EXPECT_THROW(expandInputs({d / "missing.yaml"}, false), InputError);
	std::filesystem::create_directory(d / "empty");
	EXPECT_THROW(expandInputs({d / "empty"}, false), InputError);
}

TEST(Convert, PlanNamesOutputsAndRefusesCollisions)
{
	OutputPlan plan;
	plan.outputs = {"out/{name}.csv"};
	plan.out_dir = "res";
	plan.formats = {"svg", "json"};
	plan.plot = "{name}_fit.png";
	const auto jobs = planJobs({"m/a.yaml", "m/b.gridmap.gz"}, plan);
	ASSERT_EQ(jobs.size(), 2u);
	EXPECT_EQ(jobs[1].outputs, (std::vector<std::string>{"out/b.csv", "res/b.svg", "res/b.json"}));
	EXPECT_EQ(jobs[1].plot, "res/b_fit.png");
	EXPECT_EQ(allOutputs(jobs).size(), 8u);
	EXPECT_THROW(planJobs({"a.yaml", "b.yaml"}, {{"x.csv"}, "", "", {}, {}}), InputError);	// same file twice
	EXPECT_THROW(planJobs({"m/a.yaml", "n/a.yaml"}, {{"{name}.csv"}, "", "", {}, {}}), InputError);
	EXPECT_THROW(planJobs({"a.yaml"}, {{"x.txt"}, "", "", {}, {}}), InputError);
	EXPECT_THROW(planJobs({"a.yaml"}, {{}, "", "", {}, {}}), InputError);  // no output
	EXPECT_THROW(planJobs({"a.png"}, {{"a.png"}, "", "", {}, {}}), InputError);	 // overwrite the input
	EXPECT_THROW(planJobs({"a.yaml"}, {{"a.csv"}, "a.gif", "", {}, {}}), InputError);
}

TEST(Convert, NameTemplateIsReplacedOnce)
{
	// A map named "{name}" must not make the expansion loop (issue 12, 7).
	const auto jobs = planJobs({"m/{name}.png"}, {{"out/{name}.csv", "x_{name}_{name}.svg"}, "", "", {}, {}});
	ASSERT_EQ(jobs.size(), 1u);
	EXPECT_EQ(jobs[0].outputs, (std::vector<std::string>{"out/{name}.csv", "x_{name}_{name}.svg"}));
}

TEST(Convert, SameFileSeesThroughSpellingsSymlinksAndHardLinks)
{
	namespace fs = std::filesystem;
	TempDir d;
	rpv_io_test::writeFile(d / "a.png", "x");
	fs::create_directories(d / "sub");
	fs::create_symlink(d / "a.png", d / "sub/link.png");
	fs::create_symlink(d.path(), d / "alias");
	fs::create_hard_link(d / "a.png", d / "hard.png");
	EXPECT_TRUE(sameFile(d / "a.png", d / "sub/../a.png"));
	EXPECT_TRUE(sameFile(d / "a.png", d / "./sub/link.png"));
	EXPECT_TRUE(sameFile(d / "a.png", d / "alias/a.png"));
	EXPECT_TRUE(sameFile(d / "a.png", d / "hard.png"));
	EXPECT_TRUE(sameFile(d / "new.csv", d / "alias/new.csv"));	 // need not exist
	EXPECT_FALSE(sameFile(d / "a.png", d / "b.png"));
	EXPECT_THROW(checkOutputs({d / "alias/a.png"}, {d / "a.png"}), InputError);
	EXPECT_THROW(checkOutputs({d / "x.svg", d / "./x.svg"}, {}), InputError);	// two outputs, one file
	EXPECT_NO_THROW(checkOutputs({d / "x.svg", d / "y.svg"}, {d / "a.png"}));
	EXPECT_THROW(planJobs({d / "x.yaml"}, {{d / "c.ini"}, "", "", {}, {d / "c.ini"}}), InputError);
}

TEST(Convert, PrintablePathEscapesWhatIsNotUtf8)
{
	EXPECT_EQ(printablePath("maps/caf\xc3\xa9.png"), "maps/caf\xc3\xa9.png");  // UTF-8 kept
	EXPECT_EQ(printablePath("caf\xe9.png"), "caf\\xe9.png");
	EXPECT_EQ(printablePath("a\nb\x01\\c"), "a\\x0ab\\x01\\\\c");
	EXPECT_EQ(printablePath("\xed\xa0\x80"), "\\xed\\xa0\\x80");	 // a UTF-16 surrogate is not UTF-8
	EXPECT_EQ(printablePath("\xf0\x9f\x97\xba"), "\xf0\x9f\x97\xba");
}

TEST(OptionsIo, IniOfTheDefaultsLoadsBackEqual)
{
	const mrpt_rpv::Options defaults;
	mrpt_rpv::Options o;
	o.seed = 999;
	o.line_penalty = 0.25;
	mrpt::config::CConfigFileMemory ini(optionsIni(defaults));
	o.loadFromConfigFile(ini, kOptionsSection);
	EXPECT_EQ(optionValues(o), optionValues(defaults));
	const auto values = optionValues(defaults);
	ASSERT_EQ(values.size(), mrpt_rpv::Options::keys().size());
	for (size_t i = 0; i < values.size(); i++) EXPECT_EQ(values[i].first, mrpt_rpv::Options::keys()[i]);
}

TEST(OptionsIo, FilesAndOverridesFailWithTheirName)
{
	TempDir d;
	mrpt_rpv::Options o;
	rpv_io_test::writeFile(d / "a.ini", "[RPV]\npopulation_size = abc\n");
	rpv_io_test::writeFile(d / "b.ini", "[RPV]\nno_such_key = 1\n");
	rpv_io_test::writeFile(d / "c.ini", "[OTHER]\nx = 1\n");
	rpv_io_test::writeFile(d / "d.ini", "[RPV]\nseed = 42 ; comment\nmax_seconds = 1.5\n");
	for (const auto& [file, part] : {std::pair{"a.ini", "population_size: 'abc'"}, {"b.ini", "no_such_key"}, {"missing.ini", "no such config file"}})
		try
		{
			loadOptionsFile(d / file, o);
			ADD_FAILURE() << file;
		}
		catch (const InputError& e)
		{
			EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
			EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
		}
	std::vector<std::string> warnings;
	loadOptionsFile(d / "c.ini", o, &warnings);
	EXPECT_EQ(warnings.size(), 1u);
	loadOptionsFile(d / "d.ini", o);
	EXPECT_EQ(o.seed, 42u);
	EXPECT_DOUBLE_EQ(o.max_seconds, 1.5);
	setOption(o, "max_generations", "123");
	EXPECT_EQ(o.max_generations, 123);
	EXPECT_THROW(setOption(o, "max_generations", "12x"), std::invalid_argument);
	EXPECT_THROW(setOption(o, "seed", "5;6"), std::invalid_argument);
	EXPECT_THROW(setOption(o, "mode", "fast"), std::invalid_argument);
	EXPECT_NE(optionsSummary(o).find("max_generations=123"), std::string::npos);
}

TEST(ProgressPrinter, LinesBarSilentAndCancel)
{
	mrpt_rpv::Progress p;
	p.generation = 7;
	p.fraction_done = 0.5;
	std::ostringstream lines, bar, silent;
	std::atomic<bool> cancel{false};
	ProgressPrinter l(lines, ProgressPrinter::Style::Lines, "m", &cancel, 1000.0);
	EXPECT_TRUE(l(p));
	EXPECT_TRUE(l(p));	// not due again: printed once
	EXPECT_EQ(lines.str(), "m: generation 7 (50%), best fitness 0, 0 lines, 0.0 s\n");
	cancel = true;
	EXPECT_FALSE(l(p));
	ProgressPrinter b(bar, ProgressPrinter::Style::Bar, "m");
	EXPECT_TRUE(b(p));
	b.finish();
	EXPECT_EQ(bar.str().rfind("\rm [############............]  50%", 0), 0u) << bar.str();
	EXPECT_EQ(bar.str().back(), '\n');
	ProgressPrinter s(silent, ProgressPrinter::Style::Silent, "m");
	EXPECT_TRUE(s(p));
	EXPECT_TRUE(silent.str().empty());
	EXPECT_EQ(ProgressPrinter::styleFor(-1, false), ProgressPrinter::Style::Lines);
	EXPECT_EQ(ProgressPrinter::styleFor(-1, true), ProgressPrinter::Style::Silent);
}

TEST(Convert, WritesEveryOutputOfTheJob)
{
	TempDir d;
	LoadedMap m;
	m.grid = rpv_test::makeGrid(60, 40, 0.05, 1.05, -0.65, 1.0f);
	for (int x = 5; x < 55; x++) rpv_test::setOcc(m.grid, x, 20, 1.0f);
	m.info.path = "synthetic";
	ConvertJob job;
	job.input = "synthetic";
	for (OutputFormat f : allOutputFormats()) job.outputs.push_back(d / ("s" + extensionOf(f)));
	job.plot = d / "plot/fit.svg";
	mrpt_rpv::Options o;
	o.max_generations = 150;
	int calls = 0;
	const mrpt_rpv::StructureOptions so;
	const ConvertOutcome out = convert(m, job, o, OutputFrame::Mrpt, [&](const mrpt_rpv::Progress&) { return ++calls > 0; },
									   "convert_test", &so);
	EXPECT_GT(calls, 0);
	EXPECT_GT(out.vectorize_ms, 0);
	EXPECT_EQ(out.written.size(), job.outputs.size() + 1);
	for (const auto& w : out.written) EXPECT_TRUE(std::filesystem::is_regular_file(w)) << w;
	rpv_io_test::expectSameSegments(readSegments(d / "s.csv").segments, out.result.segments, 1e-6);
	EXPECT_GT(out.quality.recall, 0.5);
	EXPECT_TRUE(out.structure.has_value());
}

TEST(Convert, FormatsAreExtensionsNeverPaths)
{
	for (const char* bad : {"../evil.csv", "a/b.csv", ".csv", "csv.", "", "x..csv", "c sv"})
	{
		OutputPlan plan;
		plan.out_dir = "out";
		plan.formats = {bad};
		EXPECT_THROW(planJobs({"m.yaml"}, plan), InputError) << bad;
	}
	OutputPlan ok;
	ok.out_dir = "out";
	ok.formats = {"building.yaml", "csv"};
	EXPECT_EQ(planJobs({"m.yaml"}, ok).at(0).outputs.size(), 2u);
}

TEST(Convert, ARouteGraphNeedsTheStructureStage)
{
	EXPECT_THROW(checkStructureOutputs({"a.csv", "b/c.route.geojson"}, false), InputError);
	EXPECT_NO_THROW(checkStructureOutputs({"a.csv", "b/c.route.geojson"}, true));
	EXPECT_NO_THROW(checkStructureOutputs({"a.csv", "a.sdf", "a.building.yaml", "a.nav2.yaml"}, false));
}
