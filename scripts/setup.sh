#!/usr/bin/env bash
# flexflight set-up: installs the missing Debian packages, configures and
# builds (Release), then does one job. Idempotent: a second call with nothing
# changed only checks and rebuilds what changed.
#
#   scripts/setup.sh run        the main job (the default case)
#   scripts/setup.sh test       the test suite (labels unit, fmu, integration, validation; not "long")
#   scripts/setup.sh build      install and build only
#   scripts/setup.sh long       the long validation runs (CTest label "long")
#   scripts/setup.sh bench      the benchmarks (bench/*/bench_*), minutes
#   scripts/setup.sh cfd-bench  the CFD benchmark against OpenFOAM's rhoCentralFoam, up to an hour
#   scripts/setup.sh cfd-study  CFD grid-convergence studies (sting body, ARL finner, AIM-7), out/cfd_study/
#   scripts/setup.sh cfd-tables the ARL and AIM-7 coefficient tables from CFD sweeps, out/cfd_tables/ (~55 min)
#   scripts/setup.sh lint       clang-format and clang-tidy (house style, CONTRIBUTING.md) on the whole tree
#   scripts/setup.sh validate   every validation case through the Python module: out/validation/index.html
#   scripts/setup.sh fuzz       random fmi2 call sequences per shipped FMU (FF_FUZZ_SEQUENCES, 1e5)
#   scripts/setup.sh sanitize   ASan + UBSan build (build-sanitize/), labels unit, fmu, integration
#
# Environment: FF_BUILD_DIR (default: build/ in the project), FF_JOBS (default: nproc).
set -euo pipefail

job="${1:-run}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FF_BUILD_DIR:-$root/build}"
jobs="${FF_JOBS:-$(nproc)}"

packages=(
  build-essential cmake pkg-config zip unzip
  libeigen3-dev libsundials-dev coinor-libipopt-dev libpugixml-dev libzip-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libxml2-utils gmsh python3-matplotlib libboost-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy zlib1g-dev
  libopenmpi-dev openmpi-bin libmetis-dev libnanoflann-dev
)

# Only the CFD benchmark needs these (it runs OpenFOAM's rhoCentralFoam).
bench_packages=(openfoam)
# Only the style check needs these.
lint_packages=(clang-format clang-tidy)

install_missing() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "flexflight: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "flexflight: run as root, or install these Debian packages first: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build "$build" -j "$jobs"
}

install_missing "${packages[@]}"
if [ "$job" = cfd-bench ]; then install_missing "${bench_packages[@]}"; fi
if [ "$job" = lint ]; then install_missing "${lint_packages[@]}"; fi
configure_and_build

case "$job" in
  build) ;;
  run)
    # The default case: the ARL spinning finned projectile (examples/arl_finner).
    # Debian's own python3 has matplotlib; another python3 may come first on PATH.
    mkdir -p "$root/out"
    "$build/master/flexflight" run "$build/examples/arl_finner/arl_finner.ssp" \
      -o "$root/out/arl_finner.csv" --every 10
    /usr/bin/python3 "$root/examples/arl_finner/plot.py" "$root/out/arl_finner.csv" "$root/out"
    ;;
  test)
    ctest --test-dir "$build" -LE long --output-on-failure -j "$jobs"
    ;;
  long)
    ctest --test-dir "$build" -L long --output-on-failure -j "$jobs"
    ;;
  bench)
    found=0
    while IFS= read -r -d '' b; do
      found=1
      echo "== $b"
      "$b"
    done < <(find "$build/bench" -type f -executable -name 'bench_*' -print0 2>/dev/null)
    [ "$found" -eq 1 ] || echo "flexflight: no benchmarks were built" >&2
    ;;
  cfd-bench)
    cmake --build "$build" --target cfd_benchmark
    ;;
  cfd-study)
    # Mach 3, alpha 0 and 2 deg on four meshes of each family (size ratio 1.26), with
    # scripts/grid_convergence.py's tables; fmu_flow/cfd/README.md, Grid convergence.
    # Arguments: name, .geo, case file, scales, then extra options (--x-ref, --geo-set).
    study() {
      /usr/bin/python3 "$root/scripts/cfd_grid_study.py" --cfd "$build/fmu_flow/cfd/flexflight-cfd" \
        --out "$root/out/cfd_study/$1" --geo "$root/$2" --case "$root/$3" --scales "$4" \
        --alpha 0,2 --set max_iterations=1200 "${@:5}"
    }
    study sting bench/cfd/projectile_sting.geo bench/cfd/sting_study.cfg 2.5,1.984,1.575,1.25
    study arl_finner examples/arl_finner/arl_finner_cfd.geo examples/arl_finner/cfd_study.cfg \
      1.0,0.794,0.63 --x-ref 8.6561
    # The AIM-7's refined family (missile_cfd.geo, family = 1: nose, fins, base edge).
    study aim7_family1 examples/flexible_missile/missile_cfd.geo \
      examples/flexible_missile/cfd_study.cfg 1.0,0.794,0.63 --x-ref 9.7537 --geo-set family=1 \
      --set max_iterations=1500
    ;;
  cfd-tables)
    # Coefficient-model tables from second-order Euler sweeps on the finest mesh of each grid
    # family (scripts/cfd_table.py); the shipped copies are fmu_flow/resources/
    # {arl_finner,aim7}_cfd_coefficients.csv. Cmq and Clp come from the strip model's tables.
    tables="$root/out/cfd_tables"
    mkdir -p "$tables"
    cfd_table() {
      /usr/bin/python3 "$root/scripts/cfd_table.py" --cfd "$build/fmu_flow/cfd/flexflight-cfd" \
        --threads "$jobs" "$@"
    }
    cfd_table --name arl_finner --out "$tables/arl_finner" \
      --geo "$root/examples/arl_finner/arl_finner_cfd.geo" --scale 0.63 \
      --case "$root/examples/arl_finner/cfd_study.cfg" --mach 2.8,2.95,3.1 --alpha 0,2,5,10 \
      --moment-center 0.09211 --cant 0.021468 \
      --strip-table "$build/fmu_flow/aero/fmu/arl_finner_coefficients.csv"
    res="$root/fmu_flow/resources"
    "$build/fmu_flow/aero/flexflight-strip-table" --body "$res/aim7_body.csv" \
      --fins "$res/aim7_fins.csv" --drag "$res/aim7_drag.csv" --diameter 0.203 --x-cg 1.98 \
      --mach 2.8,3.0 --body-strips 200 --fin-strips 10 -o "$tables/aim7_strip_coefficients.csv"
    cfd_table --name aim7 --out "$tables/aim7" \
      --geo "$root/examples/flexible_missile/missile_cfd.geo" --geo-set family=1 --scale 0.63 \
      --case "$root/examples/flexible_missile/cfd_study.cfg" --mach 2.8,3.0 --alpha 0,2,4 \
      --moment-center 1.98 --strip-table "$tables/aim7_strip_coefficients.csv"
    ;;
  lint)
    bash "$root/scripts/lint.sh" "$build" "$jobs"
    ;;
  validate)
    # The validation report (scripts/validation/): every case, its reference,
    # value, error, tolerance and verdict, plots inline; exits 1 when a case fails.
    PYTHONPATH="$build/master/python${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 \
      "$root/scripts/validation/validate.py" --build "$build" --out "$root/out/validation"
    ;;
  fuzz)
    # Seeded random fmi2 call sequences, each in a forked child (crash = signal,
    # hang = alarm); exits non-zero on any crash, hang or oracle violation.
    sequences="${FF_FUZZ_SEQUENCES:-100000}"
    status=0
    for fmu in RigidBody Flow Modal; do
      "$build/tests/fuzz/flexflight-fuzz" "$build/fmus/$fmu.fmu" --sequences "$sequences" \
        --seed 2026 --alarm 60 || status=1
    done
    exit "$status"
    ;;
  sanitize)
    # AddressSanitizer + UndefinedBehaviorSanitizer build in its own folder
    # (FF_SANITIZE: the sanitizer-only false warnings off, FMUs kept loaded,
    # CTest timeouts x25), then the unit, fmu and integration labels.
    san="${FF_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    if [ ! -f "$san/CMakeCache.txt" ]; then
      cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFF_SANITIZE=ON \
        -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
        -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
        -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
    fi
    cmake --build "$san" -j "$jobs"
    # FF_MAX_FILE_BYTES: an instrumented Flow.so is ~97 MB, above the 64 MiB default cap on an
    # archive entry.
    FF_MAX_FILE_BYTES=$((1 << 30)) \
    ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      ctest --test-dir "$san" -L 'unit|fmu|integration' -LE long --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: $0 run|test|build|long|bench|cfd-bench|lint|validate|fuzz|sanitize" >&2
    exit 2
    ;;
esac
