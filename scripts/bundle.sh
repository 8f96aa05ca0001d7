#!/usr/bin/env bash
# Makes a self-contained folder that runs Tide on a machine with nothing but a vendor's OpenCL
# driver (a GPU machine without Debian's packages or a network): docs/gpu.md.
#
# Usage: scripts/bundle.sh [OUT_DIR] [--tide PATH] [--ref-size N] [--ref-spp N]
#                          [--xz-level L] [--xz-min-mib M] [--max-mib M]
#   OUT_DIR        the bundle (default build/bundle); replaced if it holds an earlier bundle,
#                  refused if it holds anything else
#   --tide PATH    the binary to bundle (default build/tide; built with scripts/build.sh when
#                  that is missing)
#   --ref-size N   width and height of the PoCL reference render (256)
#   --ref-spp N    its samples per pixel (64); the statistical reference (seed 1) has 4 times as
#                  many
#   --xz-level L   xz preset of the compressed libraries (6; 1 is about 4x faster, 10% larger)
#   --xz-min-mib M libraries of at least M MiB are stored xz-compressed (4)
#   --max-mib M    the size limit, checked at the end (60)
#
# Needs (here, at bundle time): binutils, gcc, xz, oiiotool, PoCL (the reference renders).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

die() { echo "bundle.sh: error: $*" >&2; exit 1; }
t_start=$(date +%s.%N)
say() { echo "bundle.sh: [$(awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f s", b - a}')] $*"; }
usage() { sed -n '5,17p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

out="" tide="" ref_size=256 ref_spp=64 xz_level=6 xz_min_mib=4 max_mib=60
while (($#)); do
    case $1 in
        --tide) tide=${2:?--tide needs a path}; shift 2 ;;
        --ref-size) ref_size=${2:?}; shift 2 ;;
        --ref-spp) ref_spp=${2:?}; shift 2 ;;
        --xz-level) xz_level=${2:?}; shift 2 ;;
        --xz-min-mib) xz_min_mib=${2:?}; shift 2 ;;
        --max-mib) max_mib=${2:?}; shift 2 ;;
        -h|--help) usage ;;
        -*) echo "bundle.sh: error: unknown option $1" >&2; usage ;;
        *) [[ -z $out ]] || die "more than one OUT_DIR ($out, $1)"; out=$1; shift ;;
    esac
done
for v in ref_size ref_spp xz_level xz_min_mib max_mib; do
    [[ ${!v} =~ ^[0-9]+$ ]] || die "--${v//_/-} must be a whole number, got '${!v}'"
done
((xz_level <= 9)) || die "--xz-level must be 0 to 9, got $xz_level"
for t in readelf nm strip gcc xz oiiotool sha256sum awk ldd; do
    command -v "$t" >/dev/null || die "$t is not installed (scripts/install-deps.sh --test installs oiiotool; binutils, gcc and xz-utils come with the build packages)"
done

# The binary.
if [[ -z $tide ]]; then
    tide=$root/build/tide
    if [[ ! -x $tide ]]; then
        say "no $tide: building it with scripts/build.sh"
        "$root/scripts/build.sh" || die "scripts/build.sh failed"
    fi
fi
[[ -f $tide && -x $tide ]] || die "--tide $tide: not an executable file"
tide=$(realpath "$tide")
readelf -h "$tide" 2>/dev/null | grep -q 'Machine:.*X86-64' || die "$tide is not an x86-64 ELF file"

# The output folder: staged beside itself, moved into place at the end.
out=${out:-$root/build/bundle}
mkdir -p "$(dirname "$out")"
out=$(realpath -m "$out")
if [[ -e $out ]]; then
    [[ -d $out ]] || die "$out exists and is not a directory"
    if [[ -n $(ls -A "$out") && ! -f $out/MANIFEST ]]; then
        die "$out is not empty and holds no earlier bundle (no MANIFEST): not replacing it"
    fi
fi
stage=$(mktemp -d "$out.staging.XXXXXX")
work=$(mktemp -d)
trap 'rm -rf "$stage" "$work"' EXIT
chmod 755 "$stage"
mkdir -p "$stage"/{bin,lib/xz,lib/glibc,scenes,reference}

# --- The libraries: the NEEDED closure of the binary, through `ldd`'s name-to-path map -------
ldd "$tide" >"$work/ldd.txt" 2>&1 || die "ldd $tide failed: $(cat "$work/ldd.txt")"
if grep -q 'not found' "$work/ldd.txt"; then
    die "ldd $tide: libraries not found here: $(grep 'not found' "$work/ldd.txt" | awk '{print $1}' | tr '\n' ' ')"
fi
awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' "$work/ldd.txt" >"$work/map.txt"
path_of() { awk -v n="$1" '$1 == n {print $2; exit}' "$work/map.txt"; }
needed() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]$/\1/p'; }

# The Debian package of each library ("path package" per line; one dpkg call for all, under
# both of the names that merged /usr gives a file).
awk '{print $2}' "$work/map.txt" | while read -r p; do echo "$p"; realpath "$p"; done | sort -u >"$work/paths"
if command -v dpkg >/dev/null; then
    xargs -r dpkg -S <"$work/paths" 2>/dev/null | awk -F': ' '{print $2, $1}' >"$work/owners" || true
fi
touch "$work/owners"
package_of() {  # path
    local p
    p=$(awk -v f="$1" '$1 == f {print $2; exit}' "$work/owners")
    [[ -n $p ]] || p=$(awk -v f="$(realpath "$1")" '$1 == f {print $2; exit}' "$work/owners")
    echo "${p%%:*}"
}
# glibc's own libraries stay with the host (a copy goes to lib/glibc for hosts whose glibc is
# older than the bundle needs, see below): by name, and by the package that owns the file.
is_glibc() {  # soname path
    case $1 in ld-linux*|libc.so.*|libm.so.*|libdl.so.*|libpthread.so.*|librt.so.*|libresolv.so.*|\
               libutil.so.*|libanl.so.*|libmvec.so.*|libnss_*|libBrokenLocale.so.*|libthread_db.so.*|\
               libc_malloc_debug.so.*) return 0 ;;
    esac
    local owner
    owner=$(package_of "$2")
    [[ $owner == libc6 || $owner == libc6-* ]]
}

# Libraries replaced by stubs (lib/README.stubs says which and why): OpenImageIO links the
# readers of formats Tide never opens, and they pull in most of the 400 MB that `ldd` lists:
# OpenCV (its image interop and camera capture), DCMTK (DICOM), FFmpeg (movies), OpenVDB
# (volumes), libheif (HEIF/AVIF) and LibRaw (camera raw). Each stub defines the symbols its
# importers bind to (all libraries here are linked with BIND_NOW, so every one must resolve at
# load); a stub function that is ever called prints its library and symbol and exits 127.
stubbed="libopencv_core.so.406 libopencv_imgproc.so.406 libopencv_videoio.so.406
         libdcmimage.so.17 libdcmimgle.so.17 libdcmdata.so.17 liboflog.so.17 libofstd.so.17
         libavcodec.so.59 libavformat.so.59 libavutil.so.57 libswscale.so.6
         libopenvdb.so.10.0 libheif.so.1 libraw_r.so.20"
stubbed=$(echo "$stubbed" | tr -s " \n" "  ")
# Stub functions that OpenImageIO calls while it loads, from static initializers of the headers
# it includes; their stubs return (0) instead of exiting. DCMTK's DiRegister registers its
# colour-image module with dcmimgle: with no DICOM reader, there is nothing to register.
# LibRaw's version string is asked for when OpenImageIO lists its plugins (before any write):
# its stub returns "not bundled".
noops="_ZN10DiRegisterC1Ev _ZN10DiRegisterD1Ev _ZN10DiRegisterC2Ev _ZN10DiRegisterD2Ev"
strfuncs="libraw_version"
is_stubbed() { [[ " $stubbed " == *" $1 "* ]]; }

for f in keep stub glibc edges; do : >"$work/$f.txt"; done
declare -A seen=()
queue=("$tide")
while ((${#queue[@]})); do
    f=${queue[0]}
    queue=("${queue[@]:1}")
    for n in $(needed "$f"); do
        echo "$f $n" >>"$work/edges.txt"
        [[ -n ${seen[$n]:-} ]] && continue
        seen[$n]=1
        p=$(path_of "$n")
        if [[ -z $p ]]; then
            case $n in ld-linux*) echo "$n /lib64/$n" >>"$work/glibc.txt"; continue ;; esac
            die "$n (NEEDED by $f) is not in ldd's list"
        fi
        if is_stubbed "$n"; then echo "$n $p" >>"$work/stub.txt"
        elif is_glibc "$n" "$p"; then echo "$n $p" >>"$work/glibc.txt"
        else echo "$n $p" >>"$work/keep.txt"; queue+=("$p")
        fi
    done
done
total_ldd=$(awk '{print $2}' "$work/map.txt" | xargs -r stat -L -c %s | awk '{s += $1} END {print s}')
say "ldd lists $(wc -l <"$work/map.txt") libraries ($((total_ldd / 1048576)) MiB); kept $(wc -l <"$work/keep.txt"), stubbed $(wc -l <"$work/stub.txt"), glibc $(wc -l <"$work/glibc.txt")"

# Copies, stripped of everything the loader does not need.
cp "$tide" "$stage/bin/tide"
strip --strip-unneeded "$stage/bin/tide"
while read -r n p; do
    cp -L "$p" "$stage/lib/$n"
    chmod u+w "$stage/lib/$n"
    strip --strip-unneeded "$stage/lib/$n"
done <"$work/keep.txt"
# xz, to unpack the compressed libraries there (it needs liblzma, kept above through libtiff).
xzbin=$(command -v xz)
cp -L "$xzbin" "$stage/bin/xz"
for n in $(needed "$stage/bin/xz"); do
    [[ -f $stage/lib/$n ]] || is_glibc "$n" "$(ldd "$xzbin" | awk -v n="$n" '$1 == n {print $3}')" ||
        die "xz needs $n, which is not in the bundle"
done

say "copied and stripped the kept libraries"
# --- Stubs ------------------------------------------------------------------------------------
# Dynamic symbols: "bare version type size(hex) U|D bind" per line; version is "-" when none, and
# starts with "@" for a definition's default version (name@@VERSION).
dynsyms() {  # (nm: ten times faster than readelf on libraries of 60,000 symbols)
    nm -D -S --with-symbol-versions "$1" | awk '
        { if (NF == 4) { size = $2; t = $3; name = $4 } else if (NF == 3) { size = 0; t = $2; name = $3 }
          else if (NF == 2) { size = 0; t = $1; name = $2 } else next
          ver = "-"
          if (name ~ /@/) { i = index(name, "@"); ver = substr(name, i + 1); name = substr(name, 1, i - 1) }
          if (name == "" || t == "A") next
          if (t == "U") { print name, ver, "-", 0, "U", "GLOBAL"; next }
          if (t == "w" || t == "v") { print name, ver, "-", 0, "U", "WEAK"; next }
          type = (t ~ /^[TtWi]$/) ? "FUNC" : "OBJECT"
          print name, ver, type, size, "D", (t ~ /^[WV]$/ ? "WEAK" : "GLOBAL") }'
}
# Every symbol the kept objects define (bare names): a stub must not shadow one of them.
mkdir -p "$work/dyn"
for f in "$tide" $(awk '{print $2}' "$work/keep.txt"); do dynsyms "$f" >"$work/dyn/$(basename "$f")"; done
cat "$work/dyn/"* | awk '$5 == "D" {print $1}' | sort -u >"$work/kept-defs.txt"
# What each kept object binds to outside the kept objects (its strong references).
for f in "$work/dyn/"*; do
    awk 'FILENAME == ARGV[1] { kept[$1] = 1; next } $5 == "U" && $6 != "WEAK" && !($1 in kept)' \
        "$work/kept-defs.txt" "$f" >"$f.wanted"
done
# Versions that each importer needs from each file (readelf -V, the .gnu.version_r section).
verneeds() {
    readelf -V -W "$1" | awk '
        /File: / { for (i = 1; i <= NF; i++) if ($i == "File:") file = $(i + 1) }
        /Name: / && file != "" { for (i = 1; i <= NF; i++) if ($i == "Name:") print file, $(i + 1) }
        /^Version symbols section|^Version definition section/ { file = "" }'
}
{
    echo "Stubs: these libraries are not bundled. Each file of that name here defines only the"
    echo "symbols the bundled libraries bind to, and exits 127 naming the library and symbol if"
    echo "one of its functions is called (OpenImageIO reading a format Tide never reads)."
    echo
} >"$stage/lib/README.stubs"
# The reporter every stub function jumps to; tide_stub_library (hidden, in each stub's assembly)
# is its library's name.
cat >"$work/stub-missing.c" <<'EOF'
#include <stdio.h>
#include <unistd.h>
extern const char tide_stub_library[] __attribute__((visibility("hidden")));
__attribute__((visibility("hidden"), noreturn)) void tide_stub_missing(const char *symbol) {
    fprintf(stderr, "tide bundle: %s is not bundled (a stub stands in for it) and %s was called: "
            "this part of OpenImageIO does not work from the bundle\n", tide_stub_library, symbol);
    fflush(stderr);
    _exit(127);
}
EOF
gcc -c -fPIC -O1 -o "$work/stub-missing.o" "$work/stub-missing.c" || die "the stubs' reporter did not compile"
while read -r s sp; do
    importers=$(awk -v s="$s" '$2 == s {print $1}' "$work/edges.txt" | sort -u)
    dynsyms "$sp" | awk '$5 == "D"' >"$work/defs"
    : >"$work/wanted"
    : >"$work/versions"
    for k in $importers; do
        is_stubbed "$(basename "$k")" && continue
        cat "$work/dyn/$(basename "$k").wanted" >>"$work/wanted"
        vn=$work/dyn/$(basename "$k").verneed
        [[ -f $vn ]] || verneeds "$k" >"$vn"
        awk -v s="$s" '$1 == s {print $2}' "$vn" >>"$work/versions"
    done
    # symbol, version node, type, size: the importers' references that this library defines
    # and no kept library does.
    awk 'FILENAME == ARGV[1] { v = $2; dflt = sub(/^@/, "", v)
                               def[$1 SUBSEP v] = $3 " " $4
                               if (!($1 in any) || dflt) any[$1] = v " " $3 " " $4; next }
         { if ($1 in done) next
           if ($2 != "-") { if (!($1 SUBSEP $2 in def)) next; print $1, $2, def[$1 SUBSEP $2] }
           else { if (!($1 in any)) next; print $1, any[$1] }
           done[$1] = 1 }' "$work/defs" "$work/wanted" | sort -u >"$work/syms"
    awk '$2 != "-" {print $2}' "$work/syms" >>"$work/versions"
    sort -u -o "$work/versions" "$work/versions"
    if awk '{print $1}' "$work/syms" | sort | uniq -d | grep -q .; then
        die "stub $s: a symbol is needed in two versions (not handled): $(awk '{print $1}' "$work/syms" | sort | uniq -d | head -3)"
    fi
    if grep -qvE '^[A-Za-z_.$][A-Za-z0-9_.$]* ' "$work/syms"; then
        die "stub $s: a symbol name the assembler cannot take: $(grep -vE '^[A-Za-z_.$][A-Za-z0-9_.$]* ' "$work/syms" | head -1)"
    fi
    # Assembly: functions jump to one reporter with their name; data are zeroed objects of the
    # real size.
    awk -v lib="$s" -v noops="$noops" -v strfuncs="$strfuncs" '
        BEGIN { print "\t.text"; n = split(noops, w, " "); for (i = 1; i <= n; i++) noop[w[i]] = 1
                n = split(strfuncs, w, " "); for (i = 1; i <= n; i++) strf[w[i]] = 1 }
        function hex(s,   i, n) { n = 0; s = tolower(s)
                                  for (i = 1; i <= length(s); i++) n = n * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
                                  return n }
        { name[NR] = $1; type[NR] = $3; size[NR] = hex($4); if (size[NR] <= 0) size[NR] = 8 }
        END {
            for (i = 1; i <= NR; i++) if (type[i] == "FUNC" || type[i] == "IFUNC" || type[i] == "NOTYPE") {
                printf "\t.globl %s\n\t.type %s, @function\n%s:\n", name[i], name[i], name[i]
                if (name[i] in noop) printf "\txorl %%eax, %%eax\n\tret\n"
                else if (name[i] in strf) printf "\tleaq .Lnotbundled(%%rip), %%rax\n\tret\n"
                else printf "\tleaq .Ln%d(%%rip), %%rdi\n\tjmp tide_stub_missing\n", i
            }
            print "\t.data"
            for (i = 1; i <= NR; i++) if (type[i] == "OBJECT" || type[i] == "COMMON") {
                printf "\t.globl %s\n\t.type %s, @object\n\t.size %s, %d\n\t.balign 16\n%s:\n\t.zero %d\n", name[i], name[i], name[i], size[i], name[i], size[i]
            }
            print "\t.section .tbss,\"awT\",@nobits"
            for (i = 1; i <= NR; i++) if (type[i] == "TLS") {
                printf "\t.globl %s\n\t.type %s, @tls_object\n\t.size %s, %d\n\t.balign 16\n%s:\n\t.zero %d\n", name[i], name[i], name[i], size[i], name[i], size[i]
            }
            print "\t.section .rodata"
            printf "\t.globl tide_bundle_stub\n\t.type tide_bundle_stub, @object\n\t.globl tide_stub_library\n\t.hidden tide_stub_library\n"
            printf "tide_bundle_stub:\ntide_stub_library:\t.string \"%s\"\n", lib
            print ".Lnotbundled:\t.string \"not bundled\""
            for (i = 1; i <= NR; i++) if (type[i] == "FUNC" || type[i] == "IFUNC" || type[i] == "NOTYPE") printf ".Ln%d:\t.string \"%s\"\n", i, name[i]
            print "\t.section .note.GNU-stack,\"\",@progbits"
        }' "$work/syms" >"$work/stub.s"
    if awk '$3 != "FUNC" && $3 != "IFUNC" && $3 != "NOTYPE" && $3 != "OBJECT" && $3 != "COMMON" && $3 != "TLS"' "$work/syms" | grep -q .; then
        die "stub $s: a symbol type not handled: $(awk '$3 != "FUNC" && $3 != "OBJECT" && $3 != "TLS" && $3 != "NOTYPE" && $3 != "IFUNC" && $3 != "COMMON"' "$work/syms" | head -1)"
    fi
    # Version script: every version an importer needs, each with its symbols; unversioned
    # symbols go with the first (an unversioned reference binds to a default version).
    awk 'FILENAME == ARGV[1] { nodes[++n] = $1; next }
         { if ($2 == "-") { if (n) un[++u] = $1; else plain[++p] = $1 } else members[$2] = members[$2] "\t\t" $1 ";\n" }
         END {
             if (!n) { printf "{\n\tglobal:\n\t\ttide_bundle_stub;\n"; for (i = 1; i <= p; i++) printf "\t\t%s;\n", plain[i]; print "\tlocal: *;\n};"; exit }
             for (j = 1; j <= n; j++) {
                 printf "%s {\n\tglobal:\n%s", nodes[j], members[nodes[j]]
                 if (j == 1) { print "\t\ttide_bundle_stub;"; for (i = 1; i <= u; i++) printf "\t\t%s;\n", un[i] }
                 if (j == n) print "\tlocal: *;"
                 print "};"
             }
         }' "$work/versions" "$work/syms" >"$work/stub.map"
    gcc -shared -fPIC -O1 -o "$stage/lib/$s" -Wl,-soname,"$s" -Wl,--version-script,"$work/stub.map" \
        -Wl,-z,now "$work/stub-missing.o" "$work/stub.s" 2>"$work/gcc.err" ||
        die "stub $s did not build: $(head -5 "$work/gcc.err")"
    strip --strip-unneeded "$stage/lib/$s"
    printf '%-28s %5d symbols for %s (real: %s, %d KiB)\n' "$s" "$(wc -l <"$work/syms")" \
        "$(for k in $importers; do basename "$k"; done | tr '\n' ' ')" "$sp" $(($(stat -L -c %s "$sp") / 1024)) >>"$stage/lib/README.stubs"
done <"$work/stub.txt"

say "built the stubs"
# --- glibc: a copy for hosts older than the newest GLIBC_ version the bundle needs ------------
glibc_needed=$(for f in "$stage/bin/"* "$stage/lib/"*.so*; do readelf -V -W "$f" 2>/dev/null; done |
    grep -o 'Name: GLIBC_2\.[0-9]*' | sed 's/Name: GLIBC_//' | sort -V | tail -1)
[[ -n $glibc_needed ]] || die "found no GLIBC_ version the binary needs (readelf -V)"
echo "$glibc_needed" >"$stage/lib/glibc/NEEDED"
gdir=$(dirname "$(path_of libc.so.6)")
for n in libc.so.6 libm.so.6 libdl.so.2 libpthread.so.0 librt.so.1 libresolv.so.2; do
    [[ -f $gdir/$n ]] || die "$gdir/$n is missing"
    cp -L "$gdir/$n" "$stage/lib/glibc/$n"
done
cp -L /lib64/ld-linux-x86-64.so.2 "$stage/lib/glibc/ld-linux-x86-64.so.2"

# --- Compress the large libraries --------------------------------------------------------------
min_bytes=$((xz_min_mib * 1048576))
for f in "$stage/lib/"*.so*; do
    [[ -f $f ]] || continue
    if (($(stat -c %s "$f") >= min_bytes)); then
        t0=$(date +%s.%N)
        xz -"$xz_level" -T2 -c "$f" >"$stage/lib/xz/$(basename "$f").xz"
        say "$(basename "$f"): $(($(stat -c %s "$f") / 1024)) KiB, xz -$xz_level $(($(stat -c %s "$stage/lib/xz/$(basename "$f").xz") / 1024)) KiB in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}') s"
        rm "$f"
    fi
done
(cd "$stage/lib/xz" && sha256sum -- *.xz 2>/dev/null) >"$stage/lib/xz/SHA256SUMS" || true

# --- The runner --------------------------------------------------------------------------------
cat >"$stage/tide" <<'RUNNER'
#!/usr/bin/env bash
# Tide from this bundle (scripts/bundle.sh; docs/gpu.md): unpacks the xz-compressed libraries
# once into $TIDE_BUNDLE_TMP (default: lib/unpacked when the bundle is writable, else
# ${TMPDIR:-/tmp}/tide-bundle-UID), puts the bundle's libraries alone on the library path, and
# runs bin/tide. If the host's glibc is older than the bundle needs (lib/glibc/NEEDED), it runs
# bin/tide through the bundle's own copy of glibc's loader instead. TIDE_BUNDLE_GLIBC=host or
# bundled forces either.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)
lib=$here/lib
err() { echo "tide bundle: error: $*" >&2; exit 1; }

need=$(cat "$lib/glibc/NEEDED")
have=$(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}' || true)
mode=${TIDE_BUNDLE_GLIBC:-auto}
case $mode in
    host|bundled) ;;
    auto) if [[ -n $have && $(printf '%s\n%s\n' "$need" "$have" | sort -V | head -1) == "$need" ]]; then
              mode=host; else mode=bundled; fi ;;
    *) err "TIDE_BUNDLE_GLIBC must be auto, host or bundled, got '$mode'" ;;
esac
run() {  # program, arguments: with the host's glibc or the bundle's
    local prog=$1; shift
    if [[ $mode == host ]]; then
        LD_LIBRARY_PATH=$libpath exec "$prog" "$@"
    fi
    exec "$lib/glibc/ld-linux-x86-64.so.2" --library-path "$libpath:$lib/glibc" --argv0 "$prog" "$prog" "$@"
}

libpath=$lib
if compgen -G "$lib/xz/*.xz" >/dev/null; then
    key=$(sha256sum "$lib/xz/SHA256SUMS" | cut -c1-16)
    if [[ -n ${TIDE_BUNDLE_TMP:-} ]]; then base=$TIDE_BUNDLE_TMP
    elif [[ -w $lib ]]; then base=$lib/unpacked
    else base=${TMPDIR:-/tmp}/tide-bundle-$(id -u)
    fi
    dir=$base/$key
    if [[ ! -f $dir/.complete ]]; then
        mkdir -p -m 700 "$base" || err "cannot create $base (set TIDE_BUNDLE_TMP to a writable directory)"
        [[ -O $base ]] || err "$base belongs to another user (set TIDE_BUNDLE_TMP)"
        tmp=$(mktemp -d "$base/unpack.XXXXXX") || err "cannot write in $base"
        for z in "$lib"/xz/*.xz; do
            name=$(basename "$z" .xz)
            ( libpath=$lib; run "$here/bin/xz" -dc "$z" ) >"$tmp/$name" ||
                { rm -rf "$tmp"; err "cannot unpack $z into $tmp (disk full?)"; }
        done
        touch "$tmp/.complete"
        mv -T "$tmp" "$dir" 2>/dev/null || rm -rf "$tmp"  # another run unpacked it first
        [[ -f $dir/.complete ]] || err "unpacking into $dir failed"
    fi
    libpath=$dir:$lib
fi
run "$here/bin/tide" "$@"
RUNNER
chmod +x "$stage/tide"

# --- The scene and the reference render --------------------------------------------------------
cp "$root/scenes/cornell-box.xml" "$stage/scenes/"
mkdir -p "$stage/scenes/cornell-box"
grep -o 'value="cornell-box/[^"]*"' "$root/scenes/cornell-box.xml" | sed 's/value="//; s/"$//' | sort -u |
    while read -r f; do cp "$root/scenes/$f" "$stage/scenes/$f"; done
cp "$root/scripts/device-check.sh" "$stage/device-check.sh"

say "compressed; running the bundle from an empty environment"
# Smoke test: the bundle alone, from outside the tree, with an empty environment.
# (The kernel caches are the caller's when set, as the tests' are, else our own.)
clean_env=(env -i PATH=/usr/bin:/bin HOME="${HOME:-/root}" TIDE_BUNDLE_TMP="$work/unpacked"
           TIDE_CACHE_DIR="${TIDE_CACHE_DIR:-$work/tide-cache}" POCL_CACHE_DIR="${POCL_CACHE_DIR:-$work/pocl-cache}")
"${clean_env[@]}" "$stage/tide" info >"$work/info.txt" 2>&1 ||
    die "the bundle does not run: $stage/tide info says: $(tail -5 "$work/info.txt")"
"${clean_env[@]}" TIDE_BUNDLE_GLIBC=bundled "$stage/tide" info >"$work/info2.txt" 2>&1 ||
    die "the bundle does not run with its own glibc: $(tail -5 "$work/info2.txt")"
"${clean_env[@]}" "$stage/tide" devices >"$stage/reference/devices.txt" 2>&1 ||
    die "tide devices failed: $(cat "$stage/reference/devices.txt")"
grep -q 'Portable Computing Language' "$stage/reference/devices.txt" ||
    die "the reference is rendered with PoCL, and the bundle's ICD loader does not find it: $(cat "$stage/reference/devices.txt")"

# The command device-check runs on the GPU, one argument per line (it adds --device and --out),
# rendered here on PoCL: device-check compares its image with this one bit for bit.
printf '%s\n' render scenes/cornell-box.xml --width "$ref_size" --height "$ref_size" \
    --spp "$ref_spp" --seed 0 >"$stage/reference/render-args"
# The statistical reference: another seed and 4 times the samples, with its per-pixel variance.
printf '%s\n' render scenes/cornell-box.xml --width "$ref_size" --height "$ref_size" \
    --spp "$((4 * ref_spp))" --seed 1 >"$stage/reference/stat-args"
for r in render:pocl stat:pocl_stat; do
    mapfile -t args <"$stage/reference/${r%%:*}-args"
    (cd "$stage" && "${clean_env[@]}" ./tide "${args[@]}" --device "Portable Computing Language" \
        --out "reference/${r#*:}.exr") >"$stage/reference/${r#*:}.log" 2>&1 ||
        die "the PoCL reference render (${args[*]}) failed: $(tail -5 "$stage/reference/${r#*:}.log")"
done
# Its per-sample variance, from the film's exact sums (kernels/shared/scene_types.h, FilmPixel):
# OpenImageIO reads a UINT channel as value / (2^32 - 1); sums are in units of 2^-24, squares
# in 2^-20; var = (sum sq - sum^2 / n) / (n - 1). Then the largest of each 3x3 neighbourhood
# (oiiotool --dilate): a pixel's own few hundred samples can miss the rare bright paths that
# its neighbours show (next to the light), and the z-test needs their variance.
ref=$stage/reference/pocl_stat.exr
ch() { echo "R=film.$1_r.$2,G=film.$1_g.$2,B=film.$1_b.$2"; }
count="R=film.count.lo,G=film.count.lo,B=film.count.lo"
oiiotool "$ref" --ch "$(ch sq hi)" --mulc 17592186040320 "$ref" --ch "$(ch sq lo)" --mulc 4095.999999046 --add \
    "$ref" --ch "$(ch sum hi)" --mulc 1099511627520 "$ref" --ch "$(ch sum lo)" --mulc 255.99999994 --add \
    --dup --mul "$ref" --ch "$count" --mulc 4294967295 --div --sub \
    "$ref" --ch "$count" --mulc 4294967295 --subc 1 --div --dilate 3x3 -d float -o "$stage/reference/pocl_stat_var.exr" \
    >"$work/oiiotool.log" 2>&1 || die "oiiotool could not make the variance image: $(tail -3 "$work/oiiotool.log")"

say "rendered the PoCL references"
# --- MANIFEST ----------------------------------------------------------------------------------
commit=$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)
dirty=""
if git -C "$root" status --porcelain --untracked-files=no 2>/dev/null | grep -q .; then
    dirty=" (the working tree had uncommitted changes)"
fi
{
    echo "Tide bundle (scripts/bundle.sh; docs/gpu.md)"
    echo "made: $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(sed -n 's/^PRETTY_NAME="\{0,1\}\([^"]*\)"\{0,1\}$/\1/p' /etc/os-release), $(uname -m)"
    echo "tide: $(head -1 "$stage/reference/pocl.log" | sed 's/:.*//'), git commit $commit$dirty, from $tide"
    echo "command: scripts/bundle.sh $out --tide $tide --ref-size $ref_size --ref-spp $ref_spp --xz-level $xz_level --xz-min-mib $xz_min_mib --max-mib $max_mib"
    echo "glibc: needs $glibc_needed or newer on the host (else the copy in lib/glibc is used: $(getconf GNU_LIBC_VERSION))"
    for r in render:pocl stat:pocl_stat; do
        echo "reference: ./tide $(tr '\n' ' ' <"$stage/reference/${r%%:*}-args")--device 'Portable Computing Language' --out reference/${r#*:}.exr"
        grep -E '^(rendered|estimated|kernels)' "$stage/reference/${r#*:}.log" | sed 's/^/  /'
    done
    sed -n 's/^  [0-9]*: /  device: /p' "$stage/reference/devices.txt"
    echo
    echo "libraries (soname, Debian package and version, bytes in the bundle):"
    while read -r n p; do
        pkg=$(package_of "$p")
        ver=$( [[ -n $pkg ]] && dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null || echo "?")
        f=$stage/lib/$n; [[ -f $f ]] || f=$stage/lib/xz/$n.xz
        printf '  %-30s %-32s %-22s %9d%s\n' "$n" "${pkg:-?}" "$ver" "$(stat -c %s "$f")" "$([[ $f == *.xz ]] && echo ' (xz)')"
    done <"$work/keep.txt"
    echo "  libOpenCL.so.1 is the ICD loader; the OpenCL drivers (the vendor's, PoCL) are the host's."
    echo "stubs (not bundled, see lib/README.stubs): $(awk '{print $1}' "$work/stub.txt" | tr '\n' ' ')"
    echo "glibc copy (lib/glibc): $(cd "$stage/lib/glibc" && echo *.so*)"
} >"$stage/MANIFEST"

# --- Size ---------------------------------------------------------------------------------------
bytes=$(du -sb "$stage" | cut -f1)
limit=$((max_mib * 1048576))
if ((bytes > limit)); then
    echo "bundle.sh: error: the bundle is $(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}') MiB, over the $max_mib MiB limit; its largest files:" >&2
    (cd "$stage" && find . -type f -printf '%s %p\n' | sort -rn | head -10 |
        awk '{printf "  %8.1f MiB  %s\n", $1 / 1048576, $2}') >&2
    exit 1
fi
echo "size: $bytes bytes ($(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}') MiB, limit $max_mib MiB)" >>"$stage/MANIFEST"

rm -rf "$out"
mv -T "$stage" "$out"
say "wrote $out: $(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}') MiB (limit $max_mib MiB); largest files:"
(cd "$out" && find . -type f -printf '%s %p\n' | sort -rn | head -6 | awk '{printf "  %8.1f MiB  %s\n", $1 / 1048576, $2}')
say "run it: $out/tide devices; check a GPU: $out/device-check.sh (or scripts/device-check.sh $out)"
