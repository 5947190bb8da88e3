#!/usr/bin/env bash
# Columba's one entry point for set-up, build, the main job and the tests.
#
#   ./make.sh build   install missing Debian packages (and the viewer page's npm packages from
#                     apps/viewer/package-lock.json), configure and build into build/
#   ./make.sh run     build, then run the paper's experiment (table and figures into results/)
#   ./make.sh results [NAME...]  build, run each named campaign (default: every campaigns/*.json
#                     but smoke) into results/NAME/ (resumable), and write its page
#                     docs/results/NAME.md (figures in docs/results/figures/NAME/) and the index
#                     docs/results/README.md
#   ./make.sh test    build, then run the whole test suite
#   ./make.sh sanitize  build with clang, AddressSanitizer and UBSan into build-asan/, then run the
#                     whole suite there with leak detection on; any sanitizer report fails
#   ./make.sh fuzz [N | Ss]  build the libFuzzer targets (tests/fuzz/) into build-asan/ and run
#                     each on N inputs (default 50000; CI's) from its seed corpus, or for S
#                     seconds ("./make.sh fuzz 600s", a long run); a crash fails
#
# Every subcommand is idempotent and quick when nothing changed.
set -euo pipefail
cd "$(dirname "$0")"

readonly PACKAGES=(
  g++ cmake make git pkg-config clang-format
  libeigen3-dev libnlopt-cxx-dev libceres-dev libboost-dev libboost-filesystem-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libgdal-dev gdal-bin proj-bin gnuplot-nox libopenmpi-dev openmpi-bin libompl-dev ompl-demos
  libpagmo-dev coinor-libipopt-dev clang-14 libclang-rt-14-dev
  nodejs npm chromium
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pandas python3-pytest
  python3-matplotlib
)
readonly BUILD_DIR=build
# The sanitizer and fuzzer build: clang 14 (libFuzzer, and ASan's leak checker), -O1 -g so that
# reports have line numbers and the suite runs in minutes; no benchmarks (they are not tests, and
# leaving them out keeps the clean build, most of the pass's time in CI, shorter). Measured on
# the 2-core VM (docs/performance.md): a clean build 25 min (1 509 s of CPU), the suite 5 min.
readonly SANITIZE_DIR=build-asan
readonly SANITIZE_CONFIGURE=(
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DCOLUMBA_WERROR=ON -DCOLUMBA_SANITIZE=ON
  -DCOLUMBA_FUZZ=ON -DCOLUMBA_BUILD_BENCHMARKS=OFF
)
JOBS=$(nproc)
readonly JOBS

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# Installed, or provided by an installed package (NodeSource's nodejs provides npm).
# The lists are read whole before grep looks at them: grep -q stops at the first match, and under
# pipefail the writer it leaves behind (killed by SIGPIPE) would fail the test.
package_present() {
  local status provided
  status=$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] && return 0
  provided=$(dpkg-query -W -f='${Status} ${Provides}\n' 2>/dev/null || true)
  grep -qE "^install ok installed .*[ ,]$1( |,|$)" <<<"$provided"
}

install_missing_packages() {
  local missing=()
  for package in "${PACKAGES[@]}"; do
    package_present "$package" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "make.sh: installing ${missing[*]}"
  as_root apt-get update
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

# three.js and esbuild for the page of `columba view`, from the committed lock file into
# apps/viewer/node_modules (not tracked); again only when the lock file changed. Returns 0 when it
# installed them, so that a build tree configured without them is configured again.
readonly VIEWER_DIR=apps/viewer
install_viewer_packages() {
  local stamp=$VIEWER_DIR/node_modules/.columba-lock
  if [ -f "$stamp" ] && cmp -s "$stamp" "$VIEWER_DIR/package-lock.json"; then return 1; fi
  echo "make.sh: npm ci in $VIEWER_DIR"
  (cd "$VIEWER_DIR" && npm ci --no-audit --no-fund) || { echo "make.sh: npm ci failed in $VIEWER_DIR" >&2; exit 1; }
  cp "$VIEWER_DIR/package-lock.json" "$stamp"
}

# Configures DIR when it has no cache yet, or again when the viewer's packages were installed.
configure() {
  local dir=$1 reconfigure=$2
  shift 2
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir" "$@"
  elif [ "$reconfigure" = yes ]; then
    cmake "$dir"
  fi
}

build() {
  install_missing_packages
  local reconfigure=no
  if install_viewer_packages; then reconfigure=yes; fi
  configure "$BUILD_DIR" "$reconfigure" -DCMAKE_BUILD_TYPE=Release -DCOLUMBA_WERROR=ON
  cmake --build "$BUILD_DIR" -j"$JOBS"
}

# The paper's experiment (campaigns/paper.json: three maps x AOQPIO, PIO, QPIO, PSO and the
# recommended hybrid, 40 runs each). An interrupted run resumes where it stopped.
run_main_job() {
  build
  local columba="$BUILD_DIR/bin/columba"
  mkdir -p results
  "$columba" bench campaigns/paper.json --out results
  "$columba" table results/results.jsonl --reference AOQPIO --format md | tee results/table.md
  "$columba" plot results/results.jsonl --out results/figures
  echo "make.sh: table in results/table.md, figures in results/figures/"
}

readonly RESULTS_DOCS=docs/results
# Pages written without figures: the scenario suite's 32 scenarios would bring some 20 MB of
# figures a page into the tree; `columba plot` or `columba view` draws them from the results.
readonly RESULTS_WITHOUT_FIGURES=(suite suite-battery scaling)

campaign_names() {
  local file
  for file in campaigns/*.json; do basename "$file" .json; done
}

# docs/results/README.md: each page with its provenance line.
write_results_index() {
  local index=$RESULTS_DOCS/README.md page name provenance
  {
    echo "# Results"
    echo
    echo "One page per campaign of campaigns/, written by \`./make.sh results NAME\` (\`columba report\`)"
    echo "from the campaign's results alone: its table, figures and what the statistics say."
    echo
    local listed=0
    for page in "$RESULTS_DOCS"/*.md; do
      [ -e "$page" ] || continue
      name=$(basename "$page" .md)
      [ "$name" = README ] && continue
      # A page assembled by hand (fleet.md) has no provenance line: it gives its own.
      provenance=$(grep -m1 '^Provenance: ' "$page" | sed 's/^Provenance: //' || true)
      echo "- [$name]($name.md): ${provenance:-commands, machine and commit on the page.}"
      listed=1
    done
    [ "$listed" -eq 1 ] || echo "No page yet: \`./make.sh results\` runs the campaigns and writes them."
  } >"$index"
  echo "make.sh: index in $index"
}

run_results() {
  local names=("$@") name
  if [ ${#names[@]} -eq 0 ]; then
    for name in $(campaign_names); do [ "$name" = smoke ] || names+=("$name"); done
  fi
  for name in "${names[@]}"; do
    if [ ! -f "campaigns/$name.json" ]; then
      echo "make.sh: no campaign '$name' (campaigns/$name.json); campaigns: $(campaign_names | paste -sd " ")" >&2
      exit 2
    fi
  done
  build
  local columba="$BUILD_DIR/bin/columba"
  mkdir -p "$RESULTS_DOCS"
  local figures
  for name in "${names[@]}"; do
    figures=()
    [[ " ${RESULTS_WITHOUT_FIGURES[*]} " == *" $name "* ]] && figures=(--no-figures)
    "$columba" bench "campaigns/$name.json" --out "results/$name"
    "$columba" report "results/$name/results.jsonl" --campaign "campaigns/$name.json" \
      --out "$RESULTS_DOCS/$name.md" --command "./make.sh results $name" "${figures[@]}"
  done
  write_results_index
}

run_tests() {
  build
  (cd "$BUILD_DIR" && OMP_NUM_THREADS=1 ctest --output-on-failure -j"$JOBS")
}

build_sanitized() {
  install_missing_packages
  local reconfigure=no
  if install_viewer_packages; then reconfigure=yes; fi
  configure "$SANITIZE_DIR" "$reconfigure" "${SANITIZE_CONFIGURE[@]}"
  cmake --build "$SANITIZE_DIR" -j"$JOBS" "$@"
}

# The sanitizers' settings for every process the suite starts (tests, the CLI they run, the SDK
# build). Reports go to files, not only to stderr, so that one in a child whose exit code a test
# does not look at still fails the pass; exitcode=86 keeps a report from passing for an expected
# "exit 1". Leaks in third-party code are suppressed one by one in tests/sanitize/lsan.supp.
export_sanitizer_options() {
  local reports=$1
  local common="exitcode=86:log_path=$reports/report:print_suppressions=0"
  export ASAN_OPTIONS="$common:detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="$common:suppressions=$PWD/tests/sanitize/lsan.supp"
  export UBSAN_OPTIONS="$common:halt_on_error=1:print_stacktrace=1"
}

# Fails, printing them, if the sanitizers wrote any report into the folder.
check_no_reports() {
  local reports=$1
  local found
  found=$(find "$reports" -type f | sort)
  [ -z "$found" ] && return 0
  echo "make.sh: $(echo "$found" | wc -l) sanitizer report(s):" >&2
  for report in $found; do
    echo "--- $report" >&2
    cat "$report" >&2
  done
  return 1
}

# The ctest names that cannot run under the sanitizers, from tests/sanitize/skip.txt (one regular
# expression per line, each with its reason after a `#`); listed, never skipped silently.
sanitizer_skip_regex() {
  local list=tests/sanitize/skip.txt regex="" line name reason
  while IFS= read -r line; do
    case "$line" in '' | '#'*) continue ;; esac
    name=${line%%#*}
    name=${name//[[:space:]]/}
    reason=${line#"${line%%#*}"}
    reason=${reason#\#}
    if [ -z "$name" ] || [ -z "${reason//[[:space:]]/}" ]; then
      echo "make.sh: $list: '$line' is not 'REGEX  # reason'" >&2
      return 1
    fi
    regex+="${regex:+|}$name"
  done <"$list"
  echo "$regex"
}

run_sanitized_tests() {
  build_sanitized
  local skip reports
  skip=$(sanitizer_skip_regex)
  reports=$PWD/$SANITIZE_DIR/sanitizer-reports
  rm -rf "$reports"
  mkdir -p "$reports"
  local exclude=()
  if [ -n "$skip" ]; then
    exclude=(-E "$skip")
    echo "make.sh: not run under the sanitizers (tests/sanitize/skip.txt):"
    grep -v '^#' tests/sanitize/skip.txt | sed '/^$/d; s/^/  /'
    (cd "$SANITIZE_DIR" && ctest -N -R "$skip" | grep 'Test *#' | sed 's/^ */  skipped: /')
  fi
  export_sanitizer_options "$reports"
  (cd "$SANITIZE_DIR" && OMP_NUM_THREADS=1 ctest --output-on-failure -j"$JOBS" "${exclude[@]}")
  check_no_reports "$reports"
  echo "make.sh: sanitizer pass clean (0 reports)"
}

# Each fuzz target on a fixed number of inputs, or for a fixed time ("600s"), starting from its
# seed corpus (read only: new inputs go to a scratch folder). A crash, leak or UBSan report stops
# the target and fails.
run_fuzzers() {
  local amount=${1:-50000} limit what
  if [[ $amount =~ ^[0-9]+$ ]]; then
    limit=(-runs="$amount") what="on $amount inputs"
  elif [[ $amount =~ ^[0-9]+s$ ]]; then
    limit=(-max_total_time="${amount%s}" -runs=-1) what="for ${amount%s} s"
  else
    echo "make.sh: fuzz takes a number of inputs (50000) or of seconds (600s), got '$amount'" >&2
    return 2
  fi
  build_sanitized --target columba_fuzz_targets
  local reports=$PWD/$SANITIZE_DIR/fuzz-reports
  rm -rf "$reports"
  mkdir -p "$reports"
  export_sanitizer_options "$reports"
  for target in "$SANITIZE_DIR"/tests/fuzz/bin/*; do
    local name scratch
    name=$(basename "$target")
    scratch=$SANITIZE_DIR/tests/fuzz/scratch/$name
    rm -rf "$scratch"
    mkdir -p "$scratch"
    echo "make.sh: fuzzing $name $what"
    if ! "$target" "${limit[@]}" -print_final_stats=1 -artifact_prefix="$scratch/" "$scratch" \
      "tests/fuzz/corpus/${name#fuzz_}" >"$scratch.log" 2>&1; then
      tail -n 40 "$scratch.log" >&2
      check_no_reports "$reports" || true
      echo "make.sh: $name failed; the input is in $scratch/" >&2
      return 1
    fi
    grep -E '^(stat::number_of_executed_units|Done [0-9]+ runs)' "$scratch.log" | sed 's/^/  /'
  done
  check_no_reports "$reports"
  echo "make.sh: every fuzz target ran $what without a crash"
}

case "${1:-}" in
  build) build ;;
  run) run_main_job ;;
  results)
    shift
    run_results "$@"
    ;;
  test) run_tests ;;
  sanitize) run_sanitized_tests ;;
  fuzz) run_fuzzers "${2:-}" ;;
  *)
    echo "usage: ./make.sh build | run | results [NAME...] | test | sanitize | fuzz [N | Ss]" >&2
    exit 2
    ;;
esac
