#!/usr/bin/env bash
# Installs Tide's dependencies from Debian 12 packages: what building and rendering need, and
# with --test also what the test suite needs. Idempotent: packages already present are
# skipped; safe to run again. Needs root (or sudo).
set -euo pipefail

# What building Tide and rendering need (the README's render command).
packages=(
  build-essential cmake pkg-config git
  ocl-icd-opencl-dev opencl-c-headers opencl-clhpp-headers pocl-opencl-icd
  libglm-dev libopenimageio-dev
  libcli11-dev libtinyobjloader-dev libpugixml-dev libassimp-dev
  zlib1g-dev  # zlib: Mitsuba's serialized meshes (and assimp's CMake package names libz.so)
  nlohmann-json3-dev  # tide batch: the jobs file; the benches' JSON
  libembree-dev       # tide bench throughput: the Embree baseline (linked into tide)
)

# --test: also what only the test suite needs (scripts/test.sh).
test_packages=(
  libgtest-dev libgmock-dev
  clang-14 libclang-rt-14-dev  # tests/fuzz: clang++ and libFuzzer (libclang_rt.fuzzer-x86_64.a)
  oclgrind                     # tests/oclgrind_check.sh
  openimageio-tools clinfo     # oiiotool in tests/cli_partial.sh; clinfo to list devices
  slurm-wlm munge parallel     # tests/cli_slurm.sh, tests/cli_parallel.sh: split renders for real
  python3-matplotlib           # tide bench convergence's PNG plots (its smoke test)
  xz-utils                     # scripts/bundle.sh (tests/bundle_check.sh): the largest libraries
)

# --peers: also what `tide bench peers` needs beside `pip install mitsuba` in a venv (not part
# of CI, whose smoke test then checks the skip path): python3-venv, and an LLVM for Dr.Jit's
# LLVM backend (Mitsuba's llvm_ad_rgb): Dr.Jit emits llvm.minimum/maximum, which x86 code
# generation learned in LLVM 17, so Debian 12's default libLLVM 14 and 15 abort on its first
# kernel; libllvm19 is Debian 12's (bookworm updates).
for arg in "$@"; do
  case "$arg" in
    --test) packages+=("${test_packages[@]}") ;;
    --peers) packages+=(python3-venv libllvm19) ;;
    *) echo "install-deps: unknown option $arg (--test, --peers)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
