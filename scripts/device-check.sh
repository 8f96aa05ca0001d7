#!/usr/bin/env bash
# Checks Tide on a machine's OpenCL GPU from a bundle made by scripts/bundle.sh (docs/gpu.md):
# lists the OpenCL platforms (registering the vendor's driver through OCL_ICD_VENDORS when no
# .icd file names it), runs a short `tide bench throughput` and the bundle's reference render
# on the GPU, and compares the image with the bundle's PoCL render of the same command.
#
# Usage: scripts/device-check.sh [BUNDLE] [--bench-args "ARGS"] [--bench-timeout S]
#                                [--render-timeout S] [--time-limit S] [--out DIR]
#   BUNDLE              the bundle (default: the folder this script is in, if it is one)
#   --bench-args ARGS   options of `tide bench throughput` (default: "--scenes
#                       cornell,spheres100k,mixed100k --rays 1048576 --repeats 3 --render-spp 2
#                       --pipeline-spp 4"; --device, --threads and --json are added); "none"
#                       skips the bench
#   --bench-timeout S   the bench is stopped after S seconds (240)
#   --render-timeout S  the render is stopped after S seconds (90)
#   --time-limit S      the whole check's limit (480): each step's timeout is cut to what is
#                       left, the bench's so as to leave the render its time
#   --out DIR           keep the logs, images and bench JSON there (default: a temporary folder,
#                       removed at the end)
# Kernel caches: TIDE_CACHE_DIR and POCL_CACHE_DIR if set, else new ones in the work folder (so
# the build times printed are a first run's).
#
# Exit status: 0 every check passed on a vendor's GPU; 1 a check failed (a render, the bench,
# the statistical comparison: the per-pixel z-test or the image means); 2 a wrong command line
# or bundle, or a bundle that does not start here; 3 every check passed, but no vendor GPU
# platform was found and they ran on another OpenCL device (PoCL); 4 no OpenCL platform at all
# (nothing ran).
set -euo pipefail

die() { echo "device-check: error: $*" >&2; exit 2; }
usage() { sed -n '7,20p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

bundle="" out="" bench_timeout=240 render_timeout=90 time_limit=480
bench_args="--scenes cornell,spheres100k,mixed100k --rays 1048576 --repeats 3 --render-spp 2 --pipeline-spp 4"
while (($#)); do
    case $1 in
        --bench-args) bench_args=${2?--bench-args needs a value}; shift 2 ;;
        --bench-timeout) bench_timeout=${2:?}; shift 2 ;;
        --render-timeout) render_timeout=${2:?}; shift 2 ;;
        --time-limit) time_limit=${2:?}; shift 2 ;;
        --out) out=${2:?}; shift 2 ;;
        -h|--help) usage ;;
        -*) echo "device-check: error: unknown option $1" >&2; usage ;;
        *) [[ -z $bundle ]] || die "more than one BUNDLE ($bundle, $1)"; bundle=$1; shift ;;
    esac
done
[[ $bench_timeout =~ ^[0-9]+$ && $render_timeout =~ ^[0-9]+$ && $time_limit =~ ^[0-9]+$ ]] ||
    die "--bench-timeout, --render-timeout and --time-limit are whole seconds"
if [[ -z $bundle ]]; then
    self=$(cd "$(dirname "$(readlink -f "$0")")" && pwd)
    [[ -f $self/MANIFEST ]] || die "give the bundle's folder (made by scripts/bundle.sh)"
    bundle=$self
fi
[[ -d $bundle ]] || die "$bundle is not a directory"
bundle=$(cd "$bundle" && pwd)
for f in MANIFEST tide reference/render-args reference/pocl.exr reference/stat-args \
         reference/pocl_stat.exr reference/pocl_stat_var.exr; do
    [[ -e $bundle/$f ]] || die "$bundle is not a complete bundle: no $f (make one with scripts/bundle.sh)"
done
tide=$bundle/tide
command -v timeout >/dev/null || die "timeout (coreutils) is not installed"

if [[ -n $out ]]; then
    mkdir -p "$out" || die "cannot create $out"
    work=$(cd "$out" && pwd)
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
export TIDE_CACHE_DIR=${TIDE_CACHE_DIR:-$work/tide-cache} POCL_CACHE_DIR=${POCL_CACHE_DIR:-$work/pocl-cache}

t_start=$(date +%s.%N)
now() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}'; }
cap() {  # seconds: at most that, and at most what is left of --time-limit (0: none left)
    awk -v a="$t_start" -v b="$(date +%s.%N)" -v t="$time_limit" -v s="$1" \
        'BEGIN {l = int(t - (b - a)); if (l < 0) l = 0; print (s < l ? s : l)}'
}
section() { echo; echo "== $* ($(now) s)"; }
declare -A took=()
timed() {  # name, log file, timeout, command...: runs it, shows its output, records seconds
    local name=$1 log=$2 limit t0 rc=0
    limit=$(cap "$3")
    shift 3
    if ((limit <= 0)); then
        echo "  $name: not run: no time left for it within --time-limit $time_limit s"
        : >"$log"
        return 124
    fi
    t0=$(date +%s.%N)
    timeout "$limit" "$@" >"$log" 2>&1 || rc=$?
    took[$name]=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
    sed 's/^/  | /' "$log"
    if ((rc == 124)); then echo "  $name: stopped after $limit s (timeout)"; fi
    echo "  $name: exit $rc, ${took[$name]} s"
    return "$rc"
}

echo "device-check of $bundle (kernel caches: $TIDE_CACHE_DIR, $POCL_CACHE_DIR)"
sed -n '1,4p' "$bundle/MANIFEST" | sed 's/^/  /'

section "host"
echo "  $(uname -srm); $(sed -n 's/^PRETTY_NAME="\{0,1\}\([^"]*\)"\{0,1\}$/\1/p' /etc/os-release 2>/dev/null || echo 'no /etc/os-release')"
echo "  glibc $(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}' || echo '?') (the bundle needs $(cat "$bundle/lib/glibc/NEEDED"); older hosts use its copy); $(nproc) CPUs"
if command -v nvidia-smi >/dev/null; then
    timeout 30 nvidia-smi --query-gpu=name,driver_version,memory.total,compute_cap --format=csv,noheader 2>&1 |
        sed 's/^/  nvidia-smi: /' || echo "  nvidia-smi failed"
else
    echo "  nvidia-smi: not installed"
fi

if ! "$tide" --help >"$work/help.log" 2>&1; then
    echo "device-check: error: the bundle's tide does not run on this host:" >&2
    sed 's/^/  /' "$work/help.log" >&2
    exit 2
fi

section "OpenCL platforms"
vendor_dirs=(/etc/OpenCL/vendors /usr/share/OpenCL/vendors)
for d in "${vendor_dirs[@]}"; do
    if compgen -G "$d/*.icd" >/dev/null; then
        for f in "$d"/*.icd; do echo "  $f: $(head -1 "$f")"; done
    else
        echo "  $d: no .icd files"
    fi
done
[[ -z ${OCL_ICD_VENDORS:-} ]] || echo "  OCL_ICD_VENDORS=$OCL_ICD_VENDORS (from the environment)"

# Devices from `tide devices`: "INDEX<TAB>GPU|CPU<TAB>PLATFORM<TAB>NAME" per device.
list_devices() {  # log file
    local t
    t=$(cap 30)
    ((t > 0)) || t=1  # (timeout 0 would mean no limit)
    timeout "$t" "$tide" devices >"$1" 2>&1 || return 1
    awk '/^platform: / { p = substr($0, 11); next }
         /^  [0-9]+: / { i = $1; sub(/:$/, "", i); name = $0; sub(/^  [0-9]+: /, "", name)
                         kind = (name ~ /\(GPU, /) ? "GPU" : "CPU"; sub(/ \((not a )?GPU, .*/, "", name)
                         print i "\t" kind "\t" p "\t" name }' "$1"
}
vendor_gpu() { awk -F'\t' '$2 == "GPU" && $3 !~ /Portable Computing Language/ {print; exit}' "$work/devices.tsv"; }

list_devices "$work/devices.log" >"$work/devices.tsv" || true
sed 's/^/  | /' "$work/devices.log"
missing=()
registered=""
if [[ -z $(vendor_gpu) ]]; then
    echo "  no vendor GPU platform registered: looking for a driver's OpenCL library"
    names=(libnvidia-opencl.so.1 libamdocl64.so libigdrcl.so)
    dirs=(/usr/lib/x86_64-linux-gnu /usr/lib64 /usr/local/nvidia/lib64 /usr/local/nvidia/lib
          /usr/lib/nvidia* /usr/lib/x86_64-linux-gnu/nvidia/current /usr/local/cuda/compat
          /opt/rocm*/lib /opt/rocm*/opencl/lib /usr/lib/x86_64-linux-gnu/intel-opencl)
    found=()
    for n in "${names[@]}"; do
        for d in "${dirs[@]}"; do
            [[ -e $d/$n ]] && found+=("$(readlink -f "$d/$n")")
        done
        for ldc in ldconfig /sbin/ldconfig /usr/sbin/ldconfig; do
            if command -v "$ldc" >/dev/null; then
                while read -r p; do found+=("$(readlink -f "$p")"); done < <("$ldc" -p 2>/dev/null |
                    awk -v n="$n" '$1 == n && $NF ~ /^\// {print $NF}')
                break
            fi
        done
    done
    mapfile -t found < <(printf '%s\n' "${found[@]}" | awk 'NF && !seen[$0]++')
    if ((${#found[@]} == 0)); then
        echo "  none of ${names[*]} in ${dirs[*]} or ldconfig's cache"
        missing+=("a vendor's OpenCL driver: no .icd file in ${vendor_dirs[*]} names a GPU driver, and none of ${names[*]} is in ${dirs[*]} or in ldconfig's cache (for NVIDIA: the driver's OpenCL library libnvidia-opencl.so.1, e.g. Debian's nvidia-opencl-icd or a container started with the compute capability)")
    else
        mkdir -p "$work/vendors"
        for d in "${vendor_dirs[@]}"; do
            compgen -G "$d/*.icd" >/dev/null && cp "$d"/*.icd "$work/vendors/"
        done
        i=0
        for p in "${found[@]}"; do
            i=$((i + 1))
            echo "$p" >"$work/vendors/device-check-$i.icd"
            echo "  found $p: registered as $work/vendors/device-check-$i.icd"
            if [[ -x $bundle/lib/glibc/ld-linux-x86-64.so.2 ]]; then
                "$bundle/lib/glibc/ld-linux-x86-64.so.2" --list "$p" 2>&1 | grep -E 'not found|error' |
                    sed "s|^|  $(basename "$p") needs: |" || true
            fi
        done
        export OCL_ICD_VENDORS=$work/vendors
        registered=" (registered by device-check through OCL_ICD_VENDORS=$OCL_ICD_VENDORS)"
        list_devices "$work/devices2.log" >"$work/devices.tsv" || true
        sed 's/^/  | /' "$work/devices2.log"
        if [[ -z $(vendor_gpu) ]]; then
            echo "  the ICD loader still finds no vendor GPU; its debug output:"
            OCL_ICD_DEBUG=15 timeout 30 "$tide" devices 2>&1 | tail -20 | sed 's/^/  | /' || true
            missing+=("a working vendor OpenCL platform: ${found[*]} registered through OCL_ICD_VENDORS, but the ICD loader found no GPU device on it (see its debug output above)")
        fi
    fi
fi

gpu=$(vendor_gpu)
on_gpu=1
if [[ -n $gpu ]]; then
    IFS=$'\t' read -r dev _ platform name <<<"$gpu"
    echo "  the check runs on device $dev: $name ($platform)$registered"
else
    on_gpu=0
    first=$(head -1 "$work/devices.tsv")
    if [[ -z $first ]]; then
        echo
        echo "device-check: NO OPENCL PLATFORM at all: nothing ran. Missing:"
        for m in "${missing[@]}"; do echo "  - $m"; done
        echo "  - any OpenCL platform (the ICD loader found none; PoCL would do for a CPU run)"
        exit 4
    fi
    IFS=$'\t' read -r dev _ platform name <<<"$first"
    echo "  NO GPU PLATFORM FOUND: the check runs on device $dev, $name ($platform), instead"
fi

fail=0
section "tide bench throughput"
if [[ $bench_args == none ]]; then
    echo "  skipped (--bench-args none)"
else
    read -r -a bargs <<<"$bench_args"
    # What is left, less the render's timeout and a minute for the comparisons.
    bench_limit=$(( $(cap "$time_limit") - render_timeout - 60 ))
    ((bench_limit < bench_timeout)) || bench_limit=$bench_timeout
    timed bench "$work/bench.log" "$bench_limit" "$tide" bench throughput "${bargs[@]}" \
        --device "$dev" --threads "$(nproc)" --json "$work/bench.json" || fail=1
fi

# The reference's command on the device. Its image is compared with the PoCL render of the same
# command bit for bit, and with the statistical reference (another seed, 4x the samples) by
# Mitsuba's z-test: for two independent images of N and R samples per pixel the difference has
# the variance of one image of N R / (N + R) samples, the --spp given. The z-test looks at
# each pixel; the difference of the image means, in standard errors, must also stay within 4.
mapfile -t args <"$bundle/reference/render-args"
spp_of() { awk '$0 == "--spp" {getline; print; exit}' "$1"; }
spp=$(spp_of "$bundle/reference/render-args")
spp_ref=$(spp_of "$bundle/reference/stat-args")
spp_z=$(awk -v n="$spp" -v r="$spp_ref" 'BEGIN {printf "%.6g", n * r / (n + r)}')
cd "$bundle"
section "tide ${args[*]} --device $dev"
ok=1
timed render "$work/render.log" "$render_timeout" "$tide" "${args[@]}" --device "$dev" --out "$work/render.exr" || { fail=1; ok=0; }

bitwise="not compared" stat="not run"
section "bitwise: against the bundle's PoCL render of the same command"
if ((ok)); then
    rc=0
    timed compare_exact "$work/compare_exact.log" 60 "$tide" compare "$work/render.exr" reference/pocl.exr --exact || rc=$?
    case $rc in
        0) bitwise="yes: identical film sums" ;;
        1) bitwise="no: the images differ (expected where the device's arithmetic differs from PoCL's)" ;;
        *) bitwise="error (compare exited $rc)"; fail=1 ;;
    esac
fi
section "statistical: against the PoCL reference of seed 1 at $spp_ref spp (Mitsuba's z-test, --spp $spp_z)"
if ((ok)); then
    rc=0
    timed compare_stat "$work/compare_stat.log" 60 "$tide" compare "$work/render.exr" reference/pocl_stat.exr \
        --variance reference/pocl_stat_var.exr --spp "$spp_z" || rc=$?
    se=$(sed -n 's/.*mean Y .*, \([-+0-9.]*\) standard errors).*/\1/p' "$work/compare_stat.log")
    case $rc in
        0|1) if [[ -z $se ]]; then stat="error (no mean Y in compare's output)"; fail=1
             elif ((rc == 1)); then stat="FAIL (per-pixel z-test)"; fail=1
             elif awk -v z="$se" 'BEGIN {exit !(z > 4 || z < -4)}'; then stat="FAIL (image means $se standard errors apart, more than 4)"; fail=1
             else stat="PASS (per-pixel z-test; image means $se standard errors apart, within 4)"; fi ;;
        *) stat="error (compare exited $rc)"; fail=1 ;;
    esac
fi

section "summary"
line_of() { grep -m1 "$1" "$2" 2>/dev/null | sed 's/^ *//' || echo "-"; }
echo "  device: $dev: $name ($platform)$registered"
[[ -f $work/bench.log ]] && echo "  bench throughput: ${took[bench]:+${took[bench]} s}${took[bench]:-not run}"
echo "  render: ${took[render]:-?} s; $(line_of '^rendered' "$work/render.log"); $(line_of '^kernels' "$work/render.log")"
echo "  the same on PoCL: $(grep -m1 '^  rendered' "$bundle/MANIFEST" | sed 's/^ *//')"
echo "  bitwise against PoCL: $bitwise"
echo "  statistical against PoCL: $stat ($(line_of 'pixel channels passing' "$work/compare_stat.log"); $(line_of 'mean Y' "$work/compare_stat.log"))"
echo "  total: $(now) s"
[[ -n $out ]] && echo "  logs and images: $work"
if ((fail)); then
    echo "device-check: FAILED (see above)"
    exit 1
fi
if ((!on_gpu)); then
    echo "device-check: no vendor GPU platform was found; every check passed, but on $name ($platform), not on a GPU. Missing:"
    for m in "${missing[@]}"; do echo "  - $m"; done
    exit 3
fi
echo "device-check: passed on $name ($platform)"
