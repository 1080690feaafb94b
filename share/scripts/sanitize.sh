#!/usr/bin/env bash
# Sanitizer builds and runs of the test suite (see tests/fuzz/README.md).
#   bash share/scripts/sanitize.sh [asan|tsan] [extra ctest args...]
# asan (default): AddressSanitizer + UndefinedBehaviorSanitizer
#   (-fno-sanitize-recover=undefined: any UB report fails the test),
#   build dir build-asan; runs the whole test suite but the hostile one
#   (it caps the apps' address space, which ASan cannot run in) and the tests
#   of tests/bench's ground-truth generators (not the product): neither is
#   built (RPV_BUILD_HOSTILE_TESTS, RPV_BUILD_GT_TESTS = OFF), nor the two
#   paper-mode convergence tests of lse_arena (100 s each under ASan).
# tsan: ThreadSanitizer, build dir build-tsan; runs the parallel
#   code's tests: every test of tests/vectorize_test.cpp and
#   tests/enhanced_test.cpp (the enhanced mode runs its tiles on threads)
#   and every test with "Thread" in its name.
# Both: -O1 -g1 (line tables: file:line in every report, a faster build than
# -g), RPV_BUILD_BENCH=OFF, the compiler of CXX (default c++), nice'd.
# Suppressions (proven false positives in system libraries only) are in
# tests/fuzz/sanitizers/. Environment: SAN_BUILD (build dir), SAN_FLAGS
# ("-O1 -g1"), SAN_JOBS (build jobs, nproc), SAN_CTEST_JOBS (2), SAN_TIMEOUT
# (default per-test timeout, s: 900).
set -euo pipefail
cd "$(dirname "$0")/../.."
here=$(pwd)
kind=${1:-asan}
shift || true
case $kind in
asan) sanitize=address,undefined ;;
tsan) sanitize=thread ;;
*) echo "sanitize: unknown kind '$kind' (asan | tsan)" >&2; exit 2 ;;
esac
build=${SAN_BUILD:-build-$kind}
jobs=${SAN_JOBS:-$(nproc)}
ctest_jobs=${SAN_CTEST_JOBS:-2}
supp="$here/tests/fuzz/sanitizers"

generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
start=$(date +%s)
nice cmake -S . -B "$build" "${generator[@]}" \
	-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${SAN_FLAGS:--O1 -g1}" \
	-DRPV_SANITIZE="$sanitize" -DRPV_BUILD_BENCH=OFF -DRPV_BUILD_TESTS=ON -DRPV_BUILD_APPS=ON \
	-DRPV_BUILD_HOSTILE_TESTS=OFF -DRPV_BUILD_GT_TESTS=OFF >/dev/null
nice cmake --build "$build" -j"$jobs"
built=$(date +%s)
echo "sanitize: $kind build took $((built - start)) s"

# Reports go to stderr (ctest --output-on-failure shows them); the first
# error ends the process with a failure.
# verify_asan_link_order=0: the fault tests LD_PRELOAD a small shim
# (tests/faults/fsync_eio.cpp) into the sanitized apps, ahead of libasan.
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:verify_asan_link_order=0:suppressions=$supp/asan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
# Tests that build a consumer project (tests/consumer) link it against the
# sanitized library: CMake takes LDFLAGS as the consumer's linker flags.
export LDFLAGS="-fsanitize=$sanitize"

# The hostile suite (tests/hostile) runs the apps under an address-space cap
# (RLIMIT_AS), which AddressSanitizer's shadow memory cannot live with; it
# runs in the normal build's ctest only.
filter=(-LE hostile)
# The two paper-mode convergence tests of lse_arena (tests/lse_arena_test.cpp:
# the paper's algorithm run to its best sketch, 10 s in the normal build) take
# 100 s each under ASan and add no code path the other paper-mode tests do not
# run: they run in the normal build's ctest only.
if [ "$kind" = asan ]; then filter+=(-E '^LseArena\.PaperMode'); fi
if [ "$kind" = tsan ]; then
	suites=$(grep -hoE '^TEST(_P|_F)?\(([A-Za-z0-9_]+)' tests/vectorize_test.cpp tests/enhanced_test.cpp |
		sed 's/.*(//' | sort -u | paste -sd'|')
	filter+=(-R "Thread|^([A-Za-z0-9_]+/)?($suites)\\.")
fi
# Sanitized code runs 2-10x slower: a longer default timeout than the normal
# suite's, and 5x the TIMEOUT of tests that set their own (e.g. the apps'
# 120 s; ctest reads them from the generated files, patched here only; a
# value above 300 s is taken as patched already).
find "$build/tests" -name '*.cmake' -exec perl -pi -e 's/\bTIMEOUT (\d+)/"TIMEOUT " . ($1 <= 300 ? $1 * 5 : $1)/ge' {} +
set +e
nice ctest --test-dir "$build" --output-on-failure -j"$ctest_jobs" --timeout "${SAN_TIMEOUT:-900}" "${filter[@]}" "$@"
rc=$?
set -e
echo "sanitize: $kind tests took $(($(date +%s) - built)) s (exit $rc)"
exit "$rc"
