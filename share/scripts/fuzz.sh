#!/usr/bin/env bash
# Fuzzes mrpt_rpv's parsers with libFuzzer (see tests/fuzz/README.md).
#   bash share/scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
# Builds tests/fuzz as its own CMake project with clang (ASan + UBSan +
# libFuzzer) into build-fuzz/, then runs each target (default: all) for
# SECONDS_PER_TARGET (default 60) on a working copy of its seed corpus
# (tests/fuzz/corpus/<target>/ is never written). Per target: a log in
# build-fuzz/logs/<target>.log, crash / timeout / OOM inputs in
# build-fuzz/artifacts/<target>/. Writes the table to build-fuzz/results.md.
# Exits 1 if any target found a crash, hang or OOM.
# Environment: FUZZ_BUILD (build dir), FUZZ_TIMEOUT (s per input, 10),
# FUZZ_RSS_MB (2048), FUZZ_JOBS (build jobs, nproc), FUZZ_NICE (10).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
build=${FUZZ_BUILD:-build-fuzz}
timeout=${FUZZ_TIMEOUT:-10}
rss=${FUZZ_RSS_MB:-2048}
jobs=${FUZZ_JOBS:-$(nproc)}
nice_level=${FUZZ_NICE:-10}

all_targets=$(sed -n 's/^set(RPV_FUZZ_TARGETS \(.*\))$/\1/p' tests/fuzz/CMakeLists.txt)
targets=("$@")
if ((${#targets[@]} == 0)); then read -r -a targets <<<"$all_targets"; fi
for t in "${targets[@]}"; do
	[[ " $all_targets " == *" $t "* ]] || { echo "fuzz: unknown target '$t' (targets: $all_targets)" >&2; exit 2; }
done

cxx=${CXX:-$(command -v clang++ || command -v clang++-14 || true)}
[ -n "$cxx" ] || { echo "fuzz: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
nice -n "$nice_level" cmake -S tests/fuzz -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
nice -n "$nice_level" cmake --build "$build" --target fuzz_all -j"$jobs"

mkdir -p "$build/logs" "$build/work" "$build/artifacts"
results="$build/results.md"
{
	echo "| target | seconds | executions | exec/s | cov | ft | corpus | crashes |"
	echo "|---|---:|---:|---:|---:|---:|---:|---:|"
} >"$results"
failed=0
for t in "${targets[@]}"; do
	work="$build/work/$t"
	art="$build/artifacts/$t"
	log="$build/logs/$t.log"
	mkdir -p "$work" "$art"
	echo "fuzz: $t for ${seconds}s ..."
	# The simplemap loader reads in a child process first and kills it above
	# its own memory limit (rpv_apps::loadSimpleMap): libFuzzer's per-malloc
	# limit, inherited by the child, would report that doomed allocation.
	malloc_mb=$rss
	if [ "$t" = simplemap ]; then malloc_mb=$((1 << 20)); fi
	start=$(date +%s)
	set +e
	# ASan's leak checker is off: MRPT's class registry and OpenCV keep
	# allocations to process exit by design; leaks are the ASan suite's job.
	ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=0} \
		UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
		nice -n "$nice_level" "$build/fuzz_$t" -max_total_time="$seconds" -timeout="$timeout" \
		-rss_limit_mb="$rss" -malloc_limit_mb="$malloc_mb" -print_final_stats=1 -detect_leaks=0 \
		-artifact_prefix="$art/" "$work" "tests/fuzz/corpus/$t" >"$log" 2>&1
	rc=$?
	set -e
	elapsed=$(($(date +%s) - start))
	execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
	[ -n "$execs" ] || execs=$(sed -n 's/^#\([0-9]*\).*DONE.*/\1/p' "$log" | tail -1)
	# The last status line (DONE, or the last before a crash).
	status=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
	cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$status")
	ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<<"$status")
	corp=$(sed -n 's/.*corp: \([0-9]*\)\/.*/\1/p' <<<"$status")
	eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
	crashes=$(find "$art" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' -o -name 'slow-unit-*' \) | wc -l)
	if ((rc != 0)) && ((crashes == 0)); then crashes="rc=$rc"; fi
	if [ "$crashes" != "0" ]; then failed=1; fi
	echo "| $t | $elapsed | ${execs:-?} | ${eps:-?} | ${cov:-?} | ${ft:-?} | ${corp:-?} | $crashes |" >>"$results"
	tail -1 "$results"
	if [ "$crashes" != "0" ]; then
		echo "fuzz: $t FAILED, see $log; inputs:" >&2
		find "$art" -maxdepth 1 -type f >&2
	fi
done
echo
cat "$results"
exit "$failed"
