// Atomic writes: complete file or nothing, never a temporary left behind.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io_test_util.h"

using namespace mrpt_rpv::io;
using rpv_io_test::TempDir;

TEST(AtomicFile, WritesThenRenames)
{
	TempDir d;
	std::string seen_tmp;
	writeAtomically(d / "out.png", [&](const std::string& tmp) {
		seen_tmp = tmp;
		EXPECT_FALSE(std::filesystem::exists(d / "out.png"));  // not visible yet
		rpv_io_test::writeFile(tmp, "data");
	});
	EXPECT_EQ(rpv_io_test::readFile(d / "out.png"), "data");
	EXPECT_EQ(std::filesystem::path(seen_tmp).parent_path(), std::filesystem::path(d.path()));
	EXPECT_EQ(std::filesystem::path(seen_tmp).extension(), ".png");	// writers choose by extension
	EXPECT_EQ(d.files(), std::vector<std::string>{"out.png"});
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary)
{
	TempDir d;
	rpv_io_test::writeFile(d / "out.csv", "old");
	EXPECT_THROW(writeTextAtomically(d / "out.csv",
					 [](std::ostream& o) {
						 o << "half of it";
						 throw std::runtime_error("interrupted");
					 }),
		std::runtime_error);
	EXPECT_EQ(rpv_io_test::readFile(d / "out.csv"), "old");
	EXPECT_EQ(d.files(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, OverwritesWithUsualPermissions)
{
	TempDir d;
	rpv_io_test::writeFile(d / "a.json", "old");
	const mode_t old_mask = umask(022);
	writeTextAtomically(d / "a.json", [](std::ostream& o) { o << "new"; });
	umask(old_mask);
	EXPECT_EQ(rpv_io_test::readFile(d / "a.json"), "new");
	struct stat st = {};
	ASSERT_EQ(stat((d / "a.json").c_str(), &st), 0);
	EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(AtomicFile, MissingFolderIsAnOutputError)
{
	TempDir d;
	EXPECT_THROW(writeTextAtomically(d / "nope/a.csv", [](std::ostream& o) { o << "x"; }), OutputError);
}

TEST(AtomicFile, PrepareOutputFolderCreatesAndChecks)
{
	TempDir d;
	prepareOutputFolder(d / "a/b/c/x.csv");
	EXPECT_TRUE(std::filesystem::is_directory(d / "a/b/c"));
	EXPECT_TRUE(std::filesystem::is_empty(d / "a/b/c"));  // the probe file is gone
	rpv_io_test::writeFile(d / "file", "x");
	try
	{
		prepareOutputFolder(d / "file/x.csv");
		ADD_FAILURE() << "no OutputError";
	}
	catch (const OutputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("cannot create output folder"), std::string::npos) << e.what();
	}
	EXPECT_THROW(prepareOutputFolder("/proc/rpv-no-such/x.csv"), OutputError);
	EXPECT_THROW(prepareOutputFolder(d / "a/b"), OutputError);	// a folder, not a file
	if (geteuid() != 0)	 // root writes anywhere
	{
		std::filesystem::create_directory(d / "ro");
		chmod((d / "ro").c_str(), 0555);
		EXPECT_THROW(prepareOutputFolder(d / "ro/x.csv"), OutputError);
	}
}
