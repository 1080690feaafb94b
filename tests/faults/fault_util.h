// Helpers of the fault tests: an app run as a child process (with a file size
// limit, signals, output read while it runs), and checks that an output file
// is complete (compared with the same file of a reference run).
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <vector>

#include "io/io_test_util.h"

namespace rpv_fault_test
{
namespace fs = std::filesystem;
using rpv_io_test::readFile;

/** How a child ended. */
struct Exit
{
	bool signalled = false;	 //!< killed by a signal (not an exit() of its own)
	int code = -1;	//!< exit status, or the signal number if signalled
	std::string describe() const
	{
		return signalled ? "killed by signal " + std::to_string(code) : "exit " + std::to_string(code);
	}
};

/** An app started with `args`; stdout and stderr go to one pipe read by this
 * object. With `fsize_limit` >= 0 the child runs under setrlimit(RLIMIT_FSIZE)
 * with SIGXFSZ ignored: a write past the limit fails with EFBIG, as on a full
 * disk, without root. With `preload`, that shared library is preloaded
 * (LD_PRELOAD). Killed (SIGKILL) if still running at destruction. */
class Child
{
   public:
	Child(const std::string& exe, const std::vector<std::string>& args, long long fsize_limit = -1,
		const std::string& preload = "")
	{
		std::vector<char*> argv{const_cast<char*>(exe.c_str())};
		for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
		argv.push_back(nullptr);
		// The environment, plus LD_PRELOAD (allowed before a sanitizer's runtime).
		std::vector<std::string> env_text;
		for (char** e = environ; *e; e++) env_text.push_back(*e);
		if (!preload.empty())
			env_text.insert(env_text.end(), {"LD_PRELOAD=" + preload, "ASAN_OPTIONS=verify_asan_link_order=0"});
		std::vector<char*> envp;
		for (auto& e : env_text) envp.push_back(e.data());
		envp.push_back(nullptr);
		int p[2];
		if (pipe(p) != 0) throw std::runtime_error("pipe failed");
		m_pid = fork();
		if (m_pid == 0)
		{
			// Only async-signal-safe calls between fork and exec.
			if (fsize_limit >= 0)
			{
				struct rlimit rl;
				rl.rlim_cur = rl.rlim_max = rlim_t(fsize_limit);
				setrlimit(RLIMIT_FSIZE, &rl);
				::signal(SIGXFSZ, SIG_IGN);  // kept across exec: writes fail with EFBIG
			}
			const int in = open("/dev/null", O_RDONLY);
			dup2(in, 0), dup2(p[1], 1), dup2(p[1], 2);
			close(p[0]), close(p[1]);
			execve(exe.c_str(), argv.data(), envp.data());
			_exit(127);
		}
		close(p[1]);
		m_fd = p[0];
		fcntl(m_fd, F_SETFL, O_NONBLOCK);
		m_start = std::chrono::steady_clock::now();
	}
	~Child()
	{
		if (!m_done)
		{
			kill(m_pid, SIGKILL);
			wait();
		}
		close(m_fd);
	}
	Child(const Child&) = delete;
	Child& operator=(const Child&) = delete;

	pid_t pid() const { return m_pid; }
	void signal(int sig) const { kill(m_pid, sig); }
	double seconds() const
	{
		return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
	}

	/** Reads the output until it contains `text` (true), the child closes it
	 * or `timeout_s` pass (false). */
	bool waitFor(const std::string& text, double timeout_s)
	{
		const auto t0 = std::chrono::steady_clock::now();
		while (m_out.find(text) == std::string::npos)
		{
			if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) return false;
			if (!pump(50)) return m_out.find(text) != std::string::npos;
		}
		return true;
	}

	/** Reads the output to its end and reaps the child. */
	Exit wait()
	{
		if (m_done) return m_exit;
		while (pump(200))
		{
		}
		int status = 0;
		waitpid(m_pid, &status, 0);
		m_done = true;
		m_exit.signalled = WIFSIGNALED(status);
		m_exit.code = m_exit.signalled ? WTERMSIG(status) : WEXITSTATUS(status);
		return m_exit;
	}

	const std::string& output() const { return m_out; }

   private:
	pid_t m_pid = -1;
	int m_fd = -1;
	bool m_done = false, m_eof = false;
	Exit m_exit;
	std::string m_out;
	std::chrono::steady_clock::time_point m_start;

	/** Appends what can be read within `timeout_ms`; false at end of file. */
	bool pump(int timeout_ms)
	{
		if (m_eof) return false;
		pollfd pfd{m_fd, POLLIN, 0};
		poll(&pfd, 1, timeout_ms);
		char buf[4096];
		for (;;)
		{
			const ssize_t n = read(m_fd, buf, sizeof(buf));
			if (n > 0)
			{
				m_out.append(buf, size_t(n));
				continue;
			}
			if (n == 0) m_eof = true;
			return !m_eof;	// n < 0: EAGAIN (nothing more now) or EINTR
		}
	}
};

/** Runs an app to its end. */
inline Exit run(const std::string& exe, const std::vector<std::string>& args, std::string* output = nullptr,
	long long fsize_limit = -1, const std::string& preload = "")
{
	Child c(exe, args, fsize_limit, preload);
	const Exit e = c.wait();
	if (output) *output = c.output();
	return e;
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
inline bool endsWith(const std::string& s, const std::string& e)
{
	return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/** A hidden temporary file of the atomic writer: ".NAME.tmp-XXXXXX.EXT". */
inline bool isHiddenTemp(const std::string& name) { return name.rfind('.', 0) == 0 && has(name, ".tmp-"); }

/** Files in `dir` that are neither in `outputs` (file names) nor, if
 * `temps_allowed`, hidden temporary files. */
inline std::vector<std::string> strayFiles(const std::string& dir, const std::vector<std::string>& outputs, bool temps_allowed)
{
	const std::set<std::string> ok(outputs.begin(), outputs.end());
	std::vector<std::string> stray;
	std::error_code ec;
	for (const auto& e : fs::directory_iterator(dir, ec))
	{
		const std::string n = e.path().filename().string();
		if (!ok.count(n) && !(temps_allowed && isHiddenTemp(n))) stray.push_back(n);
	}
	return stray;
}

/** The content a test writes under an output's name before a run, to see
 * whether the run replaced it. */
inline std::string previousVersion(const std::string& name) { return "previous version of " + name + "\n"; }

/** Adds a failure unless `path` is complete: it parses as its format and
 * carries what `ref` (the same output of a complete run with the same seed
 * and options) carries. `what` labels the failure. */
inline void expectComplete(const std::string& path, const std::string& ref, const std::string& what)
{
	const std::string text = readFile(path), ref_text = readFile(ref);
	SCOPED_TRACE(what + ": " + path);
	ASSERT_FALSE(ref_text.empty()) << "no reference file " << ref;
	try
	{
		if (endsWith(path, "_path.csv") || endsWith(path, ".yaml") || endsWith(path, ".pgm") || endsWith(path, ".sdf") ||
			endsWith(path, ".route.geojson"))
			EXPECT_EQ(text, ref_text) << "differs from the complete run's";
		else if (endsWith(path, ".csv") || endsWith(path, ".geojson"))
		{
			const auto got = mrpt_rpv::io::readSegments(path), want = mrpt_rpv::io::readSegments(ref);
			rpv_io_test::expectSameSegments(got.segments, want.segments, 0.0);
			EXPECT_EQ(got.meta.size(), want.meta.size());
		}
		else if (endsWith(path, ".json"))
		{
			const auto got = nlohmann::json::parse(text), want = nlohmann::json::parse(ref_text);
			std::vector<std::string> gk, wk;
			for (const auto& [k, v] : got.items()) gk.push_back(k);
			for (const auto& [k, v] : want.items()) wk.push_back(k);
			EXPECT_EQ(gk, wk);
		}
		else if (endsWith(path, ".svg"))
		{
			EXPECT_TRUE(endsWith(text, "</svg>\n")) << "SVG cut short (" << text.size() << " bytes)";
			EXPECT_EQ(rpv_io_test::parseXml(text).size(), rpv_io_test::parseXml(ref_text).size());
		}
		else if (endsWith(path, ".png"))
		{
			// A PNG ends with its IEND chunk; a cut one does not.
			EXPECT_TRUE(endsWith(text, std::string("IEND\xae\x42\x60\x82", 8))) << "PNG cut short";
			const cv::Mat got = cv::imread(path), want = cv::imread(ref);
			ASSERT_FALSE(got.empty()) << "not a readable PNG";
			EXPECT_EQ(got.size(), want.size());
		}
		else if (endsWith(path, ".dxf"))
			EXPECT_EQ(text, ref_text) << "differs from the complete run's";
		else if (endsWith(path, ".3Dscene"))
		{
			mrpt::opengl::COpenGLScene got, want;
			ASSERT_TRUE(got.loadFromFile(path)) << "not a readable 3Dscene";
			ASSERT_TRUE(want.loadFromFile(ref));
			EXPECT_EQ(got.getByClass<mrpt::opengl::CSetOfLines>()->size(), want.getByClass<mrpt::opengl::CSetOfLines>()->size());
		}
		else if (endsWith(path, ".gridmap.gz"))
		{
			const auto got = mrpt_rpv::io::loadMap(path), want = mrpt_rpv::io::loadMap(ref);
			EXPECT_EQ(got.grid.getRawMap(), want.grid.getRawMap());
		}
		else
			ADD_FAILURE() << "no completeness check for this kind of file";
	}
	catch (const std::exception& e)
	{
		ADD_FAILURE() << "does not parse: " << e.what();
	}
}

/** Adds a failure unless `path` is absent, the previous version (if
 * `previous` is not empty) or complete (see expectComplete()). */
inline void expectAbsentPreviousOrComplete(
	const std::string& path, const std::string& previous, const std::string& ref, const std::string& what)
{
	if (!fs::exists(path)) return;
	if (!previous.empty() && readFile(path) == previous) return;
	expectComplete(path, ref, what);
}

}  // namespace rpv_fault_test
