#!/usr/bin/env bash
# Sets up a Debian 12 machine for Seaway, builds it, and runs one of:
#   demo  the main job: a headless demo case writing images, video and CSV to out/demo
#   test  the whole test suite (ctest), failing when a test fails
#   sanitize  core, the command line and their tests built with AddressSanitizer and
#         UndefinedBehaviorSanitizer (no render, no studio) into build-sanitize/, run without
#         the slow tests; any report fails the run
#   tsan  core, the command line, the studio's run worker and their tests built with
#         ThreadSanitizer into build-tsan/; runs the tests of runs in threads (RunThreads.*:
#         parallel runs, a cancel from another thread), the sweeps with --jobs 2 and the
#         studio's run worker (studio_run_worker: runs, cancel, a controller destroyed mid-run,
#         every hand-over to the GUI thread); any report fails the run. OpenMP (the panel
#         method's loops) runs on one thread: Debian's libgomp is not instrumented, and its
#         barriers would be reported as races
#   fuzz [RUNS]  libFuzzer on every reader (packaging/fuzz.sh; clang)
# Installs only the Debian packages that are missing (apt-get update first).
set -euo pipefail
mode=${1:-demo}
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SEAWAY_BUILD_DIR:-$top/build}
jobs=${SEAWAY_JOBS:-2}

case "$mode" in
  demo|test|build|sanitize|tsan|fuzz) ;;
  *) echo "usage: $0 demo|test|build|sanitize|tsan|fuzz [RUNS]" >&2; exit 2 ;;
esac

# Packages: install only what is missing.
mapfile -t wanted < <(grep -v '^\s*#' "$top/packaging/debian-packages.txt" | sed '/^\s*$/d')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}"
fi

if [ "$mode" = sanitize ]; then
  sbuild=${SEAWAY_SANITIZE_DIR:-$top/build-sanitize}
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g"
  cmake -S "$top" -B "$sbuild" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEAWAY_BUILD_RENDER=OFF \
    -DSEAWAY_BUILD_STUDIO=OFF -DSEAWAY_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
  cmake --build "$sbuild" -j "$jobs"
  cd "$sbuild"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --output-on-failure -j "$jobs" --timeout 3000 -LE slow
  exit $?
fi

if [ "$mode" = tsan ]; then
  tbuild=${SEAWAY_TSAN_DIR:-$top/build-tsan}
  cmake -S "$top" -B "$tbuild" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEAWAY_BUILD_RENDER=OFF \
    -DSEAWAY_BUILD_STUDIO=ON -DSEAWAY_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread -O1 -g" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
  cmake --build "$tbuild" -j "$jobs" --target seaway test_core_dynamics test_core_analysis test_cli \
    test_studio_run_worker
  cd "$tbuild"
  export OMP_NUM_THREADS=1
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  ctest --output-on-failure -j "$jobs" --timeout 3000 -R 'RunThreads|[Ss]weep|studio_run_worker'
  exit $?
fi

if [ "$mode" = fuzz ]; then
  exec bash "$top/packaging/fuzz.sh" "${2:-1000000}"
fi

# Configure and build.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSEAWAY_WERROR=$werror
cmake --build "$build" -j "$jobs"

case "$mode" in
  build) ;;
  test)
    cd "$build"
    ctest --output-on-failure -j "$jobs" --timeout 1500
    ;;
  demo)
    exec bash "$top/packaging/demo.sh" "$build/app/cli/seaway" "$top/out/demo"
    ;;
esac
