#include "hostile_util.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <atomic>
#include <thread>
#include <regex>
#include <sstream>

namespace hostile
{
namespace
{
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string shellQuote(const std::string& s)
{
	if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
						  std::string::npos)
		return s;
	std::string q = "'";
	for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

/** Appends what `fd` has now; false at its end. */
bool drain(int fd, std::string& to)
{
	char buf[8192];
	for (;;)
	{
		const ssize_t n = read(fd, buf, sizeof(buf));
		if (n > 0)
		{
			to.append(buf, size_t(n));
			continue;
		}
		return n != 0;	// 0: end of file; < 0: EAGAIN or EINTR
	}
}

/** The child's side between fork() and exec(): async-signal-safe calls only. */
[[noreturn]] void execChild(const char* exe, char* const* argv, const Launch& r, int out_fd, int err_fd)
{
	setpgid(0, 0);
	struct rlimit as;
	as.rlim_cur = as.rlim_max = rlim_t(r.max_memory);
	setrlimit(RLIMIT_AS, &as);
	struct rlimit core;
	core.rlim_cur = core.rlim_max = 0;
	setrlimit(RLIMIT_CORE, &core);
	struct sigaction dfl;
	std::memset(&dfl, 0, sizeof(dfl));
	dfl.sa_handler = SIG_DFL;
	for (const int s : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD}) sigaction(s, &dfl, nullptr);
	sigset_t none;
	sigemptyset(&none);
	sigprocmask(SIG_SETMASK, &none, nullptr);
	const int in = open("/dev/null", O_RDONLY);
	dup2(in, 0), dup2(out_fd, 1), dup2(err_fd, 2);
	if (!r.cwd.empty() && chdir(r.cwd.c_str()) != 0) _exit(126);
	execv(exe, argv);
	_exit(127);
}

void setNonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

/** Reads both pipes, sends the signal, enforces the timeout and reaps the
 * child. */
void superviseChild(pid_t pid, const Launch& r, int out_fd, int err_fd, Outcome& o)
{
	const auto t0 = Clock::now();
	Clock::time_point t_sig;
	bool sent = false, out_open = true, err_open = true;
	for (;;)
	{
		pollfd p[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
		poll(p, 2, 20);
		if (out_open) out_open = drain(out_fd, o.out);
		if (err_open) err_open = drain(err_fd, o.err);
		int status = 0;
		struct rusage ru;
		std::memset(&ru, 0, sizeof(ru));
		if (wait4(pid, &status, WNOHANG, &ru) == pid)
		{
			o.seconds = since(t0);
			if (sent) o.after_signal_s = std::chrono::duration<double>(Clock::now() - t_sig).count();
			o.signalled = WIFSIGNALED(status);
			o.sig = o.signalled ? WTERMSIG(status) : 0;
			o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
			o.max_rss_mb = ru.ru_maxrss / 1024;
			break;
		}
		if (r.signal && !sent && since(t0) >= r.signal_at_s)
		{
			kill(pid, r.signal);
			sent = true;
			t_sig = Clock::now();
		}
		if (!o.timed_out && since(t0) >= r.timeout_s)
		{
			o.timed_out = true;
			kill(-pid, SIGKILL);
			kill(pid, SIGKILL);
		}
	}
	kill(-pid, SIGKILL);  // what it left behind (a probe child holding the pipes)
	const auto t_end = Clock::now();
	while ((out_open || err_open) && since(t_end) < 0.5)
	{
		pollfd p[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
		poll(p, 2, 20);
		if (out_open) out_open = drain(out_fd, o.out);
		if (err_open) err_open = drain(err_fd, o.err);
	}
}

const char* signalName(int s)
{
	switch (s)
	{
		case SIGSEGV: return "SIGSEGV";
		case SIGABRT: return "SIGABRT";
		case SIGBUS: return "SIGBUS";
		case SIGKILL: return "SIGKILL";
		case SIGINT: return "SIGINT";
		case SIGTERM: return "SIGTERM";
		case SIGFPE: return "SIGFPE";
		case SIGILL: return "SIGILL";
		case SIGPIPE: return "SIGPIPE";
		default: return "a signal";
	}
}

std::vector<std::string> lines(const std::string& text)
{
	std::vector<std::string> out;
	std::stringstream ss(text);
	for (std::string l; std::getline(ss, l);)
		if (l.find_first_not_of(" \t\r") != std::string::npos) out.push_back(l);
	return out;
}
}  // namespace

const char* toolName(App app)
{
	switch (app)
	{
		case App::Convert: return "rpv-convert";
		case App::SlamPost: return "rpv-slam-post";
		case App::Match: return "rpv-match";
		case App::Merge: return "rpv-merge";
		case App::Localize: return "rpv-localize";
	}
	return "?";
}

std::string exePath(App app)
{
	if (const char* dir = std::getenv("RPV_HOSTILE_BIN"); dir && *dir) return std::string(dir) + "/" + toolName(app);
	switch (app)
	{
		case App::Convert: return RPV_CONVERT_EXE;
		case App::SlamPost: return RPV_SLAM_POST_EXE;
		case App::Match: return RPV_MATCH_EXE;
		case App::Merge: return RPV_MERGE_EXE;
		case App::Localize: return RPV_LOCALIZE_EXE;
	}
	return "";
}

std::string Outcome::describe() const
{
	char t[160];
	if (timed_out)
		std::snprintf(t, sizeof(t), "timed out: still running after %.1f s (killed), %ld MB", seconds, max_rss_mb);
	else if (signalled)
		std::snprintf(t, sizeof(t), "killed by %s (%d) after %.2f s, %ld MB", signalName(sig), sig, seconds, max_rss_mb);
	else
		std::snprintf(t, sizeof(t), "exit %d after %.2f s, %ld MB", code, seconds, max_rss_mb);
	std::string s = t;
	if (after_signal_s >= 0)
	{
		std::snprintf(t, sizeof(t), " (%.2f s after our signal)", after_signal_s);
		s += t;
	}
	return s;
}

std::string Outcome::summary() const
{
	std::string s = command + "\n  -> " + describe();
	const auto l = lines(err);
	for (size_t i = 0; i < l.size() && i < 6; i++) s += "\n  stderr: " + l[i].substr(0, 300);
	if (l.size() > 6) s += "\n  stderr: ... (" + std::to_string(l.size()) + " lines)";
	return s;
}

Outcome run(const Launch& r)
{
	Outcome o;
	o.app = r.app;
	const std::string exe = exePath(r.app);
	std::vector<std::string> argv_text{exe};
	argv_text.insert(argv_text.end(), r.args.begin(), r.args.end());
	std::vector<char*> argv;
	for (auto& a : argv_text)
	{
		argv.push_back(a.data());
		o.command += (o.command.empty() ? "" : " ") + shellQuote(a);
	}
	argv.push_back(nullptr);
	int out_p[2], err_p[2];
	if (pipe2(out_p, O_CLOEXEC) != 0 || pipe2(err_p, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
	const pid_t pid = fork();
	if (pid < 0) throw std::runtime_error("fork failed");
	if (pid == 0) execChild(exe.c_str(), argv.data(), r, out_p[1], err_p[1]);
	setpgid(pid, pid);
	close(out_p[1]), close(err_p[1]);
	setNonBlocking(out_p[0]), setNonBlocking(err_p[0]);
	superviseChild(pid, r, out_p[0], err_p[0], o);
	close(out_p[0]), close(err_p[0]);
	if (o.code == 127 && !o.signalled) o.err += "\n(could not execute " + exe + ")";
	return o;
}

double startupSeconds(App app)
{
	Launch r;
	r.app = app;
	r.args = {"--version"};
	r.timeout_s = 30;
	return run(r).seconds;
}

std::vector<Outcome> runAll(const std::vector<Launch>& runs, size_t parallel)
{
	std::vector<Outcome> out(runs.size());
	std::atomic<size_t> next{0};
	auto worker = [&] {
		for (size_t i; (i = next++) < runs.size();) out[i] = run(runs[i]);
	};
	std::vector<std::thread> pool;
	for (size_t k = 0; k < std::max<size_t>(1, std::min(parallel, runs.size())); k++) pool.emplace_back(worker);
	for (auto& t : pool) t.join();
	return out;
}

// --- checks ------------------------------------------------------------------

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool containsNoCase(const std::string& text, const std::string& part)
{
	auto lower = [](std::string s) {
		for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
		return s;
	};
	return contains(lower(text), lower(part));
}

::testing::AssertionResult endedByItself(const Outcome& o)
{
	if (o.timed_out || o.signalled) return ::testing::AssertionFailure() << o.summary();
	return ::testing::AssertionSuccess();
}

::testing::AssertionResult exitedWith(const Outcome& o, std::vector<int> codes)
{
	if (auto e = endedByItself(o); !e) return e;
	if (std::find(codes.begin(), codes.end(), o.code) == codes.end())
	{
		std::string want;
		for (const int c : codes) want += (want.empty() ? "" : " or ") + std::to_string(c);
		return ::testing::AssertionFailure() << "expected exit " << want << ": " << o.summary();
	}
	return ::testing::AssertionSuccess();
}

std::string backtraceLine(const std::string& err)
{
	static const std::regex location(R"(\.(cpp|h|hpp|cc)(:\d+|\(\d+\)))");
	static const std::regex frame(R"(^\s*\[\s*(\d+|0x[0-9a-fA-F]+)\s*\])");
	for (const auto& l : lines(err))
	{
		if (containsNoCase(l, "MRPT exception") || containsNoCase(l, "call stack") || containsNoCase(l, "backtrace") ||
			containsNoCase(l, "callstack") || std::regex_search(l, frame) || std::regex_search(l, location))
			return l;
	}
	return "";
}

/** `text` contains one of the "|"-separated alternatives of `names`. */
bool containsAnyOf(const std::string& text, const std::string& names)
{
	std::stringstream ss(names);
	for (std::string n; std::getline(ss, n, '|');)
		if (contains(text, n)) return true;
	return names.empty();
}

::testing::AssertionResult badInput(
	const Outcome& o, const std::string& name, const std::vector<std::string>& keywords, size_t max_lines, bool verbose)
{
	if (auto e = exitedWith(o, {2}); !e) return e;
	const std::string prefix = std::string(toolName(o.app)) + ": ";
	std::vector<std::string> msg;
	for (const auto& l : lines(o.err))
		if (l.rfind("Try '", 0) != 0) msg.push_back(l);
	auto fail = [&](const std::string& why) { return ::testing::AssertionFailure() << why << ": " << o.summary(); };
	if (const auto bt = backtraceLine(o.err); !bt.empty() && !verbose) return fail("a backtrace line on stderr ('" + bt + "')");
	if (msg.size() > max_lines && !verbose) return fail(std::to_string(msg.size()) + " lines on stderr, not a one-line message");
	const auto it = std::find_if(msg.begin(), msg.end(), [&](const std::string& l) {
		if (l.rfind(prefix, 0) != 0 || !containsAnyOf(l, name)) return false;
		if (keywords.empty()) return true;
		return std::any_of(keywords.begin(), keywords.end(), [&](const std::string& k) { return containsNoCase(l, k); });
	});
	if (it == msg.end())
		return fail("no line '" + prefix + "...' naming '" + name + "'" +
					(keywords.empty() ? "" : " with any of {" + join(keywords) + "}"));
	return ::testing::AssertionSuccess();
}

// --- files ---------------------------------------------------------------------

TempDir::TempDir()
{
	const char* base = std::getenv("TMPDIR");
	std::string t = std::string(base && *base ? base : "/tmp") + "/rpv-hostile-XXXXXX";
	if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
	m_path = t;
}

TempDir::~TempDir()
{
	if (std::getenv("RPV_HOSTILE_KEEP")) return;
	std::error_code ec;
	chmod(m_path.c_str(), 0700);
	for (auto it = fs::recursive_directory_iterator(m_path, ec); !ec && it != fs::recursive_directory_iterator();
		 it.increment(ec))
		if (it->is_directory(ec) && !it->is_symlink(ec)) chmod(it->path().c_str(), 0700);
	fs::remove_all(m_path, ec);
}

std::string readBytes(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

void writeBytes(const std::string& path, const std::string& bytes)
{
	std::ofstream f(path, std::ios::binary | std::ios::trunc);
	f.write(bytes.data(), std::streamsize(bytes.size()));
	if (!f) throw std::runtime_error("cannot write " + path);
}

FileState FileState::of(const std::string& path)
{
	FileState s;
	struct stat st;
	if (stat(path.c_str(), &st) != 0) return s;
	s.exists = true;
	s.dev = st.st_dev;
	s.ino = st.st_ino;
	s.bytes = readBytes(path);
	return s;
}

::testing::AssertionResult unchanged(const std::string& path, const FileState& before)
{
	const FileState now = FileState::of(path);
	if (!now.exists) return ::testing::AssertionFailure() << path << " (an input) was removed";
	if (now.dev != before.dev || now.ino != before.ino)
		return ::testing::AssertionFailure() << path << " (an input) was replaced (another inode)";
	if (now.bytes != before.bytes)
		return ::testing::AssertionFailure() << path << " (an input) was overwritten (" << before.bytes.size() << " -> "
											 << now.bytes.size() << " bytes)";
	return ::testing::AssertionSuccess();
}

std::vector<std::string> listFiles(const std::string& dir)
{
	std::vector<std::string> out;
	std::error_code ec;
	for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
		 !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
		if (!it->is_directory(ec) || it->is_symlink(ec)) out.push_back(fs::relative(it->path(), dir, ec).string());
	std::sort(out.begin(), out.end());
	return out;
}

std::vector<std::string> hiddenTemporaries(const std::string& dir)
{
	std::vector<std::string> out;
	for (const auto& f : listFiles(dir))
	{
		const std::string name = fs::path(f).filename().string();
		if (name.rfind('.', 0) == 0 && contains(name, ".tmp-")) out.push_back(f);
	}
	return out;
}

::testing::AssertionResult holdsExactly(const std::string& dir, std::vector<std::string> names)
{
	std::sort(names.begin(), names.end());
	const auto got = listFiles(dir);
	if (got == names) return ::testing::AssertionSuccess();
	return ::testing::AssertionFailure() << dir << " holds {" << join(got) << "}, expected {" << join(names) << "}";
}

std::string join(const std::vector<std::string>& v, const std::string& sep)
{
	std::string s;
	for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
	return s;
}

}  // namespace hostile
