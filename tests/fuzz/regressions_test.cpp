// Replays every committed fuzz input through its harness: the crash, hang
// and out-of-memory inputs libFuzzer found (regressions/<target>/, each
// fixed) and the seed corpora (corpus/<target>/). A harness aborts on an
// unexpected failure (harness.h), which fails the test; so does a sanitizer
// report in the sanitizer build, and a hang (ctest's timeout).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "harness.h"

namespace fs = std::filesystem;

namespace
{
std::vector<fs::path> filesIn(const fs::path& dir)
{
	std::vector<fs::path> out;
	std::error_code ec;
	if (!fs::is_directory(dir, ec)) return out;
	for (const auto& e : fs::directory_iterator(dir))
		if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
	std::sort(out.begin(), out.end());
	return out;
}

/** Runs every file of `dir` through `h`; returns how many. */
size_t replay(rpv_fuzz::Harness h, const fs::path& dir)
{
	const auto files = filesIn(dir);
	for (const auto& f : files)
	{
		SCOPED_TRACE(f.string());
		std::ifstream in(f, std::ios::binary);
		const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
		const auto t0 = std::chrono::steady_clock::now();
		h(bytes.data(), bytes.size());
		const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		EXPECT_LT(s, 20.0) << f << " takes too long (a hang found by the fuzzer?)";
	}
	return files.size();
}

class Fuzz : public testing::TestWithParam<rpv_fuzz::Target>
{
};
}  // namespace

TEST_P(Fuzz, SeedCorpusRunsClean)
{
	const fs::path dir = fs::path(RPV_FUZZ_DIR) / "corpus" / GetParam().name;
	EXPECT_GT(replay(GetParam().run, dir), 0u) << "no seed corpus in " << dir;
}

TEST_P(Fuzz, RegressionInputsRunClean)
{
	replay(GetParam().run, fs::path(RPV_FUZZ_DIR) / "regressions" / GetParam().name);
	SUCCEED();
}

INSTANTIATE_TEST_SUITE_P(Parsers, Fuzz, testing::ValuesIn(rpv_fuzz::targets()),
	[](const testing::TestParamInfo<rpv_fuzz::Target>& i) { return std::string(i.param.name); });

TEST(FuzzTargets, EveryTargetHasAHarnessAndAFolder)
{
	// The CMake list of libFuzzer targets (comma-separated) and harness.h's
	// list agree.
	std::stringstream cmake_list(RPV_FUZZ_TARGETS);
	std::vector<std::string> names;
	for (std::string n; std::getline(cmake_list, n, ',');) names.push_back(n);
	ASSERT_EQ(names.size(), rpv_fuzz::targets().size());
	for (const auto& t : rpv_fuzz::targets())
	{
		EXPECT_NE(std::find(names.begin(), names.end(), t.name), names.end()) << t.name;
		EXPECT_TRUE(fs::exists(fs::path(RPV_FUZZ_DIR) / ("fuzz_" + std::string(t.name) + ".cpp"))) << t.name;
	}
}
