#!/usr/bin/env bash
# Columba's one entry point for set-up, build, the main job and the tests.
#
#   ./make.sh build   install missing Debian packages, configure and build into build/
#   ./make.sh run     build, then run the paper's experiment (table and figures into results/)
#   ./make.sh test    build, then run the whole test suite
#
# Every subcommand is idempotent and quick when nothing changed.
set -euo pipefail
cd "$(dirname "$0")"

readonly PACKAGES=(
  g++ cmake make git pkg-config clang-format
  libeigen3-dev libnlopt-cxx-dev libceres-dev libboost-dev libboost-filesystem-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libgdal-dev gdal-bin proj-bin gnuplot-nox libopenmpi-dev openmpi-bin libompl-dev ompl-demos
  libpagmo-dev
)
readonly BUILD_DIR=build
JOBS=$(nproc)
readonly JOBS

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_missing_packages() {
  local missing=()
  for package in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "make.sh: installing ${missing[*]}"
  as_root apt-get update
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  install_missing_packages
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCOLUMBA_WERROR=ON
  fi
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

run_tests() {
  build
  (cd "$BUILD_DIR" && OMP_NUM_THREADS=1 ctest --output-on-failure -j"$JOBS")
}

case "${1:-}" in
  build) build ;;
  run) run_main_job ;;
  test) run_tests ;;
  *)
    echo "usage: ./make.sh build | run | test" >&2
    exit 2
    ;;
esac
