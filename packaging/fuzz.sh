#!/usr/bin/env bash
# Coverage-guided fuzzing of Seaway's readers with libFuzzer (tests/fuzz).
#   bash packaging/fuzz.sh [RUNS] [TARGET...]
# Builds core and the fuzz targets with clang (-fsanitize=fuzzer,address,undefined) into
# build-fuzz/ (SEAWAY_FUZZ_DIR), makes seed corpora from the sample files with that build's
# own `seaway` (cases, hulls, a bem run, a roll-decay run, wave records), then runs each
# target for RUNS executions (default 1000000; all targets unless named) one after another,
# SEAWAY_JOBS at a time. Findings (crash-*, leak-*, timeout-*, oom-*) go to
# build-fuzz/findings/TARGET/; the table of executions and findings is printed at the end and
# kept in build-fuzz/fuzz-report.txt. Exit status 1 when any target found something.
# SEAWAY_FUZZ_SECONDS caps each target's time as well (libFuzzer -max_total_time; 0: no cap):
# the report then gives the executions it reached.
# Packages: bootstrap.sh's list plus clang and libclang-rt-14-dev (installs what is missing).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-1000000}
shift || true
fbuild=${SEAWAY_FUZZ_DIR:-$top/build-fuzz}
jobs=${SEAWAY_JOBS:-2}
seconds=${SEAWAY_FUZZ_SECONDS:-0}
all=(fuzz_case fuzz_wamit fuzz_offsets fuzz_wave_record fuzz_roll_record fuzz_mesh_stl
     fuzz_mesh_ply fuzz_mesh_obj)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
case "$runs" in (*[!0-9]*|'') echo "usage: $0 [RUNS] [TARGET...]" >&2; exit 2 ;; esac

missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}"
fi

mkdir -p "$fbuild"
CC=clang CXX=clang++ cmake -S "$top" -B "$fbuild" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSEAWAY_BUILD_FUZZ=ON -DSEAWAY_BUILD_TESTS=OFF -DSEAWAY_BUILD_RENDER=OFF \
  -DSEAWAY_BUILD_STUDIO=OFF -DSEAWAY_BUILD_BENCH=OFF >"$fbuild/configure.log" 2>&1 ||
  { cat "$fbuild/configure.log"; exit 1; }
cmake --build "$fbuild" -j "$jobs" --target seaway "${targets[@]}"

# Seed corpora from the sample files.
seeds=$fbuild/seeds
seaway=$fbuild/app/cli/seaway
rm -rf "$seeds"
for t in "${all[@]}"; do mkdir -p "$seeds/$t" "$fbuild/corpus/$t" "$fbuild/findings/$t"; done
cp "$top"/resources/cases/*.yaml "$seeds/fuzz_case/"
printf '%s\0ship.speed=12 kn\0simulation.dt=0.05 s' "$(cat "$top/resources/cases/s175_roll_decay.yaml")" \
  >"$seeds/fuzz_case/with_overrides"
for ext in stl ply obj; do
  "$seaway" mesh generate box --length 20 --beam 8 --draft 3 --panels 40 --out "$seeds/fuzz_mesh_$ext/box.$ext"
  "$seaway" mesh generate wigley --length 30 --beam 3 --draft 2 --panels 60 --out "$seeds/fuzz_mesh_$ext/wigley.$ext"
  "$seaway" mesh generate hemisphere --radius 2 --panels 30 --out "$seeds/fuzz_mesh_$ext/hemisphere.$ext"
done
cat >"$seeds/fuzz_mesh_stl/ascii.stl" <<'STL'
solid tetra
facet normal 0 0 -1
outer loop
vertex 0 0 -1
vertex 0 1 -1
vertex 1 0 -1
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 -1
vertex 1 0 -1
vertex 0 0 1
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 -1
vertex 0 0 1
vertex 0 1 -1
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 1 0 -1
vertex 0 1 -1
vertex 0 0 1
endloop
endfacet
endsolid tetra
STL
cp "$top/resources/hulls/s175_offsets.csv" "$seeds/fuzz_offsets/"
wam=$fbuild/seed-work
mkdir -p "$wam"
"$seaway" bem --hull box:10,4,2 --omega 0.5,1.5 --headings 180,90 --out "$wam/box" >/dev/null
"$seaway" bem --hull box:10,4,2 --omega 0.8 --out "$wam/box1" >/dev/null
for p in box box1; do
  { cat "$wam/$p.1"; printf '\0'; cat "$wam/$p.3"; printf '\0'; cat "$wam/$p.hst"; } \
    >"$seeds/fuzz_wamit/$p"
done
"$seaway" roll-decay simulate "$top/resources/cases/s175_roll_decay.yaml" --duration 60 \
  --out "$seeds/fuzz_roll_record/simulated.csv" >/dev/null
grep -v '^#' "$top/tests/data/reference/roll_decay_analytic.csv" |
  awk -F, 'NR==1{print "time_s,roll_deg"; next} $1=="linear" && $2=="0.35"{print $5","$6}' \
  >"$seeds/fuzz_roll_record/analytic.csv"
awk 'BEGIN{print "# a regular wave, 0.5 m at 8 s"; print "time_s,elevation_m";
  for(i=0;i<200;i++){t=i*0.5; printf "%.2f,%.6f\n", t, 0.5*sin(2*3.14159265*t/8)}}' \
  >"$seeds/fuzz_wave_record/regular.csv"
awk 'BEGIN{srand(7); for(i=0;i<128;i++){printf "%.1f,%.4f,%d\n", i*0.25, rand()-0.5, i}}' \
  >"$seeds/fuzz_wave_record/noheader.csv"

# Each target: RUNS executions over its corpus (kept between runs) and seeds.
report=$fbuild/fuzz-report.txt
declare -A maxlen=([fuzz_case]=16384 [fuzz_mesh_stl]=65536 [fuzz_mesh_ply]=65536
  [fuzz_mesh_obj]=65536 [fuzz_wamit]=32768 [fuzz_offsets]=16384 [fuzz_wave_record]=16384
  [fuzz_roll_record]=16384)
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export LSAN_OPTIONS=suppressions=$top/tests/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run_one() {
  local t=$1 log=$fbuild/findings/$1/fuzz.log
  rm -rf "$fbuild/findings/$t"/{crash,leak,timeout,oom,slow-unit}-*
  local start=$SECONDS rc=0
  (cd "$fbuild/findings/$t" && "$fbuild/tests/fuzz/$t" -runs="$runs" -max_len="${maxlen[$t]}" \
    -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$fbuild/findings/$t/" \
    "$fbuild/corpus/$t" "$seeds/$t") >"$log" 2>&1 || rc=$?
  local execs findings
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  findings=$(find "$fbuild/findings/$t" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o \
    -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  printf '%-18s %12s executions %6d s  corpus %5d  findings %d  (exit %d)\n' "$t" "${execs:-?}" \
    $((SECONDS - start)) "$(ls "$fbuild/corpus/$t" | wc -l)" "$findings" "$rc"
}
export -f run_one
export fbuild seeds runs seconds
export maxlen_decl=$(declare -p maxlen)
printf '%s\n' "${targets[@]}" |
  xargs -P "$jobs" -I{} bash -c 'eval "$maxlen_decl"; run_one {}' | tee "$report.new"
{ echo "# bash packaging/fuzz.sh $runs ${targets[*]}  ($(date -u +%F), $(clang --version | head -1))"
  sort "$report.new"; } >"$report"
rm -f "$report.new"
echo "== report: $report"
! grep -q 'findings [1-9]' "$report" && ! grep -q 'exit [1-9]' "$report"
