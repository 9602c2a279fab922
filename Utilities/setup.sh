#!/usr/bin/env bash
# Sets TopoRecon up on a Debian 12 machine and runs one job.
#
#   Utilities/setup.sh demo   install what is missing, configure, build, reconstruct the
#                             bundled example (writes build/demo/*: a model, a picture, a report)
#   Utilities/setup.sh test   the same set-up, then the whole test suite through ctest
#
# The install step is idempotent and fast when everything is present: it only calls apt when a
# package is missing. BUILD_DIR overrides the build folder (default: build/ in the checkout).
# SANITIZE=1 builds with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/.
#
# Slicer side: when the Slicer build kit is present (../shared/slicer beside the checkout, or
# TOPORECON_SLICER_KIT), its real Slicer 5.2 MRML and SlicerExecutionModel libraries are built
# once into TOPORECON_SLICER_PREFIX (default ~/.cache/toporecon/slicerkit; a stamp makes later
# calls instant, ccache makes a rebuild fast) and the CLI module and the Slicer-side tests are
# built against them. Without the kit they are skipped (said so below); against a full Slicer
# build, configure with -DSlicer_DIR instead. TOPORECON_SLICER_KIT=none skips the kit.
set -euo pipefail

job="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
# SANITIZE=1: AddressSanitizer + UndefinedBehaviorSanitizer build (Docs/Reliability.md) in its
# own folder (default build-asan/), every report fatal, the TetGen children included.
sanitize_flags=()
if [ "${SANITIZE:-0}" = 1 ]; then
  build="${BUILD_DIR:-$root/build-asan}"
  # CGAL_NDEBUG: CGAL's preconditions stay off as in the Release build the sanitizers are to
  # check (isotropic remeshing's "constraints short enough" fails in most fairings: an open
  # issue 9 finding, Docs/Surfacing.md). allocator_may_return_null: an allocation that cannot
  # be made fails as in a Release build (VTK reports it) instead of ASan aborting the process.
  # Tests get 30 minutes each instead of 5 (ASan's slowdown; a crashing TetGen child's report).
  # Every check fatal (halt_on_error below); "bool" recoverable only so that CGAL's one
  # uninitialised bool can be suppressed (Testing/Sanitizers/ubsan.supp gives the reason).
  san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -fsanitize-recover=bool"
  sanitize_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g -DCGAL_NDEBUG $san"
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g $san" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" -DTOPORECON_TEST_TIMEOUT=1800)
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=1}"
  # Third-party leaks only, each with its reason (Testing/Sanitizers/lsan.supp).
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/Testing/Sanitizers/lsan.supp:print_suppressions=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$root/Testing/Sanitizers/ubsan.supp}"
fi

packages=(
  build-essential cmake pkg-config
  libvtk9-dev libvtk9-qt-dev python3-vtk9
  libinsighttoolkit5-dev libtet1.5-dev tetgen libeigen3-dev
  qtbase5-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
  libsuitesparse-dev libtbb-dev libgdcm-tools
  libcgal-dev
  xvfb xauth
)
kit="${TOPORECON_SLICER_KIT:-$root/../shared/slicer}"
if [ "$kit" != none ] && [ -f "$kit/build.sh" ]; then
  # What the kit's build.sh needs (its README), and ccache for fast rebuilds.
  packages+=(ninja-build libteem-dev libarchive-dev libcurl4-openssl-dev rapidjson-dev zlib1g-dev ccache)
else
  kit=""
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
slicer_flags=()
if [ -n "$kit" ]; then
  prefix="${TOPORECON_SLICER_PREFIX:-$HOME/.cache/toporecon/slicerkit}"
  echo "setup: Slicer libraries from $kit into $prefix (about 10 minutes the first time)"
  mkdir -p "$build"
  bash "$kit/build.sh" "$prefix" > "$build/slicerkit.log" 2>&1 || {
    tail -n 40 "$build/slicerkit.log" >&2
    echo "setup: building the Slicer kit failed (log: $build/slicerkit.log)" >&2
    exit 1
  }
  slicer_flags=(-DSlicerExecutionModel_DIR="$prefix/build/SEM" -DSlicerMRML_DIR="$prefix/build/mrml")
else
  echo "setup: no Slicer build kit (../shared/slicer or TOPORECON_SLICER_KIT): the Slicer CLI"
  echo "       module and the Slicer-side tests are skipped; -DSlicer_DIR builds them against a Slicer"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${slicer_flags[@]}" "${sanitize_flags[@]}"
cmake --build "$build" -j"$jobs"

case "$job" in
  demo)
    # The main job: a genus-1 surface through three orthogonal sections of a torus.
    out="$build/demo"
    mkdir -p "$out"
    example="$root/Resources/Examples/torus-orthogonal.contour"
    "$build/bin/toporecon" inspect "$example" > "$out/torus-orthogonal-inspect.json"
    "$build/bin/toporecon" reconstruct "$example" --genus 1 --quiet \
      -o "$out/torus-orthogonal.vtp" --report "$out/torus-orthogonal-report.json"
    xvfb-run -a -s "-screen 0 1024x768x24" \
      "$build/bin/toporecon" render "$out/torus-orthogonal.vtp" -o "$out/torus-orthogonal.png"
    echo "setup: wrote $out/torus-orthogonal.vtp (model), $out/torus-orthogonal.png (picture),"
    echo "       $out/torus-orthogonal-report.json (timings and checks)"
    ;;
  test)
    cd "$build"
    xvfb-run -a -s "-screen 0 1024x768x24" ctest --output-on-failure -j"$jobs"
    ;;
  *)
    echo "usage: $0 demo|test" >&2
    exit 2
    ;;
esac
