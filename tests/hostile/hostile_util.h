// The hostile-user suite's harness (issue 12): an app run as a child process
// with argv (no shell), stdin from /dev/null, an address-space cap
// (RLIMIT_AS), a wall-clock timeout (the child's process group is killed
// when it is exceeded) and an optional signal sent during the run; and
// the checks the issue demands of every run (exit code, one-line message
// naming the file, no backtrace, inputs untouched, no partial outputs).
#pragma once

#include <gtest/gtest.h>
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hostile
{
namespace fs = std::filesystem;

enum class App
{
	Convert,
	SlamPost,
	Match,
	Merge,
	Localize,
};

/** "rpv-convert", ... */
const char* toolName(App app);
/** The binary under test: $RPV_HOSTILE_BIN/<tool> if that variable is set,
 * else the one of the build tree (a compile definition from CMake). */
std::string exePath(App app);

constexpr uint64_t kGiB = uint64_t(1) << 30;

/** One run of an app. */
struct Launch
{
	App app = App::Convert;
	std::vector<std::string> args;
	double timeout_s = 10;	//!< then SIGKILL to the process group
	uint64_t max_memory = 2 * kGiB;	 //!< RLIMIT_AS of the child
	int signal = 0;	 //!< sent (if not 0) signal_at_s after the start
	double signal_at_s = 0;
	std::string cwd;  //!< working directory ("" = ours)
};

/** How a run ended. */
struct Outcome
{
	App app = App::Convert;
	bool signalled = false;	 //!< killed by a signal it did not handle
	int sig = 0;	//!< that signal
	int code = -1;	//!< exit status, if not signalled
	bool timed_out = false;	 //!< killed by us at Launch::timeout_s
	double seconds = 0;	 //!< start to end
	double after_signal_s = -1;	 //!< from the signal we sent to the end
	long max_rss_mb = 0;  //!< peak resident memory of the child
	std::string out, err;  //!< stdout, stderr
	std::string command;  //!< for messages: argv, shell-quoted
	/** "exit 2 after 0.31 s (12 MB)", "killed by SIGSEGV ...", "timed out ...". */
	std::string describe() const;
	/** describe() and the first lines of stderr. */
	std::string summary() const;
};

Outcome run(const Launch& r);
/** Seconds `app --version` takes now: the start-up cost of the app on this
 * machine under its present load, added to the time bounds. */
double startupSeconds(App app);
/** The runs, `parallel` at a time (for runs that block or crash rather than
 * compute), each under its own limits; outcomes in the order of `runs`. */
std::vector<Outcome> runAll(const std::vector<Launch>& runs, size_t parallel = 4);

/** Argument lists. */
inline std::vector<std::string> args(std::initializer_list<std::string> a) { return a; }

// --- checks ------------------------------------------------------------------

/** Neither killed by a signal nor timed out. */
::testing::AssertionResult endedByItself(const Outcome& o);

/** The bad-input contract: ended by itself, exit code 2, and a line
 * "<tool>: ..." on stderr that contains `name` (the file or flag, as given,
 * or one of the alternatives "a|b") and at least one of `keywords`
 * (case-insensitive; none = any problem); stderr holds at most `max_lines`
 * non-empty lines besides TCLAP's "Try '<tool> --help'." and no backtrace
 * (see backtraceLine). With `verbose` (a run with --verbose), any number of
 * lines and backtraces are allowed. */
::testing::AssertionResult badInput(const Outcome& o, const std::string& name,
	const std::vector<std::string>& keywords = {}, size_t max_lines = 1, bool verbose = false);

/** A line that belongs to an MRPT exception text or a call stack: "====
 * MRPT exception ====", "Call stack backtrace", "[ 3] 0x... in ...", a
 * "file.cpp:123:" location. "" if none. */
std::string backtraceLine(const std::string& err);

/** Ended by itself with exit code `code` (any of `codes`). */
::testing::AssertionResult exitedWith(const Outcome& o, std::vector<int> codes);

/** Contains `part`, ignoring ASCII case. */
bool containsNoCase(const std::string& text, const std::string& part);
bool contains(const std::string& text, const std::string& part);
/** `text` contains one of the "|"-separated alternatives of `names`. */
bool containsAnyOf(const std::string& text, const std::string& names);

// --- files ---------------------------------------------------------------------

/** A temporary folder, removed (made writable first) at destruction unless
 * $RPV_HOSTILE_KEEP is set. */
class TempDir
{
   public:
	TempDir();
	~TempDir();
	TempDir(const TempDir&) = delete;
	TempDir& operator=(const TempDir&) = delete;
	const std::string& path() const { return m_path; }
	/** path() + "/" + name. */
	std::string operator/(const std::string& name) const { return m_path + "/" + name; }

   private:
	std::string m_path;
};

std::string readBytes(const std::string& path);
void writeBytes(const std::string& path, const std::string& bytes);

/** What a file is: its bytes and identity, to see whether a run touched
 * an input. */
struct FileState
{
	bool exists = false;
	std::string bytes;
	dev_t dev = 0;
	ino_t ino = 0;
	static FileState of(const std::string& path);
};
/** The same bytes, device and inode as `before`. */
::testing::AssertionResult unchanged(const std::string& path, const FileState& before);

/** Names in `dir` (recursively, relative), sorted. */
std::vector<std::string> listFiles(const std::string& dir);
/** Names in `dir` (recursively) that are the atomic writer's hidden
 * temporary files (".NAME.tmp-XXXXXX.EXT"). */
std::vector<std::string> hiddenTemporaries(const std::string& dir);
/** `dir` holds exactly `names` (recursively, relative, in any order). */
::testing::AssertionResult holdsExactly(const std::string& dir, std::vector<std::string> names);

std::string join(const std::vector<std::string>& v, const std::string& sep = ", ");

}  // namespace hostile
