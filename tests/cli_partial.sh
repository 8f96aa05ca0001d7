#!/usr/bin/env bash
# Partial renders through the CLI, each checked bit for bit against one uninterrupted render:
# --samples 0:64 and 64:128 merged by tide merge; a render stopped by its time limit and
# resumed with --resume (with checkpoints on the way), also across pipelines (--pipeline
# megakernel); a render stopped by SIGTERM (it writes its outputs marked partial and exits
# 143) and resumed; --samples with --sampler sobol; the layers of Mitsuba's aov integrator. Also merge's refusals (other seed, other
# sampler, overlapping samples, not a Tide EXR, parts with duv_dx/duv_dy layers) and tide compare's exit codes (0 pass, 1 fail,
# 2 error).
# Usage: cli_partial.sh path/to/tide
set -u
source "$(dirname "$0")/cli_lib.sh"
cd "$tmp" || exit 1
size=(cornell --width 32 --height 32)
scene=("${size[@]}" --max-depth 4 --quiet)

check "render [0,128)" 0 "$tide" render "${scene[@]}" --spp 128 --out full.exr
check "render [0,64)" 0 "$tide" render "${scene[@]}" --samples 0:64 --out a.exr
check "render [64,128)" 0 "$tide" render "${scene[@]}" --samples 64:128 --out b.exr --paths 3000
check "merge" 0 "$tide" merge b.exr a.exr -o merged.exr
same "merged [0,64) + [64,128) = [0,128)" merged.exr full.exr
check "compare: [0,64) differs from [0,128)" 1 "$tide" compare a.exr full.exr --diff d.exr
[[ -f d.exr ]] || { echo "FAIL compare --diff wrote no d.exr"; fail=1; }
check "compare: within --fail 10" 0 "$tide" compare a.exr full.exr --fail 10
check "compare: 100% may fail" 0 "$tide" compare a.exr full.exr --failpercent 100
check "compare: missing file" 2 "$tide" compare a.exr missing.exr

check "render [0,64) seed 7" 0 "$tide" render "${scene[@]}" --samples 64:128 --seed 7 --out s7.exr
check "merge refuses another seed" 1 "$tide" merge a.exr s7.exr -o x.exr
grep -q "tide:seed" err || { echo "FAIL: the seed error does not name tide:seed"; fail=1; }
check "render [64,128) in double" 0 "$tide" render "${scene[@]}" --samples 64:128 \
    --precision double --out dbl.exr
check "merge refuses another precision" 1 "$tide" merge a.exr dbl.exr -o x.exr
grep -q "tide:precision" err || { echo "FAIL: the precision error does not name tide:precision"; fail=1; }
# --sampler sobol: absolute sample indices too, so [0,64) + [64,128) = [0,128); recorded as
# tide:sampler, which merge compares.
sobol=("${scene[@]}" --sampler sobol)
check "sobol render [0,128)" 0 "$tide" render "${sobol[@]}" --spp 128 --out sfull.exr
check "sobol render [0,64)" 0 "$tide" render "${sobol[@]}" --samples 0:64 --out sa.exr
check "sobol render [64,128)" 0 "$tide" render "${sobol[@]}" --samples 64:128 --out sb.exr
check "sobol merge" 0 "$tide" merge sa.exr sb.exr -o smerged.exr
same "sobol: merged [0,64) + [64,128) = [0,128)" smerged.exr sfull.exr
check "merge refuses another sampler" 1 "$tide" merge a.exr sb.exr -o x.exr
grep -q "tide:sampler" err || { echo "FAIL: the sampler error does not name tide:sampler"; fail=1; }
check "merge refuses overlapping samples" 1 "$tide" merge a.exr a.exr -o x.exr
grep -q "overlapping" err || { echo "FAIL: no 'overlapping' in the error"; fail=1; }
check "--samples 5:5 refused" 1 "$tide" render "${scene[@]}" --samples 5:5 --out x.exr
check "--samples with --spp refused" 1 "$tide" render "${scene[@]}" --samples 0:4 --spp 4 --out x.exr
check "--checkpoint without an .exr refused" 1 "$tide" render "${scene[@]}" --checkpoint 1 --out x.png
check "render a png" 0 "$tide" render "${scene[@]}" --spp 1 --out p.png
check "merge refuses a png" 1 "$tide" merge a.exr p.png -o x.exr

# Stopped by the time limit after its first wave of 5000 paths (not a whole sample), resumed
# with checkpoints every 10 ms.
check "render stopped by --time-limit" 0 "$tide" render "${scene[@]}" --spp 128 --paths 5000 \
    --time-limit 0.000001 --out part.exr
check "resume with checkpoints" 0 "$tide" render "${scene[@]}" --spp 128 --paths 7000 \
    --resume part.exr --checkpoint 0.01 --out resumed.exr
same "resumed = uninterrupted" resumed.exr full.exr
check "resume refuses other options" 1 "$tide" render "${size[@]}" --spp 128 --max-depth 5 \
    --resume part.exr --out x.exr
# The megakernel: stopped by the time limit, resumed with checkpoints by the wavefront, and a
# sample range of its own merged with the wavefront's: the pipelines never change the image.
check "megakernel stopped by --time-limit" 0 "$tide" render "${scene[@]}" --spp 128 --paths 5000 \
    --time-limit 0.000001 --pipeline megakernel --out mk-part.exr
check "megakernel part resumed by the wavefront" 0 "$tide" render "${scene[@]}" --spp 128 \
    --resume mk-part.exr --checkpoint 0.01 --out mk-resumed.exr
same "megakernel part + wavefront rest = uninterrupted" mk-resumed.exr full.exr
check "megakernel [64,128)" 0 "$tide" render "${scene[@]}" --samples 64:128 --pipeline megakernel \
    --out mk-b.exr
check "merge a wavefront and a megakernel range" 0 "$tide" merge a.exr mk-b.exr -o mk-merged.exr
same "wavefront [0,64) + megakernel [64,128) = [0,128)" mk-merged.exr full.exr

# Mitsuba's aov integrator: its layers come from sums of their own, which merge and resume
# bit for bit as the film's (compare --exact compares them too), and merge keeps the layers.
aov=("$(dirname "$0")/mitsuba/scenes/aov.xml" --width 16 --height 16 --quiet)
check "aov render [0,8)" 0 "$tide" render "${aov[@]}" --spp 8 --out aov-full.exr
check "aov render [0,3)" 0 "$tide" render "${aov[@]}" --samples 0:3 --out aov-a.exr
check "aov render [3,8)" 0 "$tide" render "${aov[@]}" --samples 3:8 --pipeline megakernel \
    --out aov-b.exr
check "aov merge" 0 "$tide" merge aov-a.exr aov-b.exr -o aov-merged.exr
same "aov: merged [0,3) + [3,8) = [0,8)" aov-merged.exr aov-full.exr
check "aov render stopped by --time-limit" 0 "$tide" render "${aov[@]}" --spp 8 --paths 1024 \
    --time-limit 0.000001 --out aov-part.exr
check "aov resume" 0 "$tide" render "${aov[@]}" --spp 8 --resume aov-part.exr --out aov-resumed.exr
same "aov: resumed = uninterrupted" aov-resumed.exr aov-full.exr
# duv_dx and duv_dy scale with the render's spp: parts of such a render are refused by merge.
duv=("$(dirname "$0")/mitsuba/scenes/aov-duv.xml" --width 8 --height 8 --quiet)
check "duv render [0,2)" 0 "$tide" render "${duv[@]}" --samples 0:2 --out duv-a.exr
check "duv render [2,4)" 0 "$tide" render "${duv[@]}" --samples 2:4 --out duv-b.exr
check "merge refuses duv_dx parts" 1 "$tide" merge duv-a.exr duv-b.exr -o duv-merged.exr
grep -q "duv-a.exr: its aov layers include duv_dx or duv_dy.*cannot be merged" "$tmp/err" ||
    { echo "FAIL merge's duv message: $(cat "$tmp/err")"; fail=1; }
# --resume keeps the requested spp, and with it the scale: its bits are the whole render's.
check "duv render [0,4)" 0 "$tide" render "${duv[@]}" --spp 4 --out duv-full.exr
# A lone --samples A:B scales by its own count, 1 / sqrt(B - A): [0,4) is --spp 4's render.
check "duv render --samples 0:4" 0 "$tide" render "${duv[@]}" --samples 0:4 --out duv-0-4.exr
same "duv: --samples 0:4 = --spp 4" duv-0-4.exr duv-full.exr
check "duv render stopped by --time-limit" 0 "$tide" render "${duv[@]}" --spp 4 --paths 16 \
    --time-limit 0.000001 --out duv-part.exr
check "duv resume" 0 "$tide" render "${duv[@]}" --spp 4 --resume duv-part.exr --out duv-res.exr
same "duv: resumed = uninterrupted" duv-res.exr duv-full.exr
for f in aov-merged.exr aov-resumed.exr; do
    oiiotool --info -v $f | grep -q 'dd.T (float).*img.A (float)' ||
        { echo "FAIL $f: no aov layers"; fail=1; }
done

# SIGTERM after the first checkpoint: the outputs are written, marked partial, exit 128 + 15.
spp=512
"$tide" render "${size[@]}" --max-depth 4 --spp $spp --paths 4096 --checkpoint 0.2 \
    --out term.exr >term.log 2>&1 &
pid=$!
for _ in $(seq 600); do
    grep -q checkpoint term.log && break
    sleep 0.05
done
kill -TERM $pid
wait $pid
rc=$?
if [[ $rc -ne 143 ]]; then
    echo "FAIL SIGTERM: exit code $rc (want 143)"
    cat term.log
    fail=1
else
    echo "ok   SIGTERM: exit 143, $(grep -o 'stopped by signal.*' term.log)"
fi
oiiotool --info -v term.exr | grep -q 'tide:partial: "1"' ||
    { echo "FAIL SIGTERM: term.exr is not marked partial"; fail=1; }
check "resume after SIGTERM" 0 "$tide" render "${scene[@]}" --spp $spp --resume term.exr \
    --out term-resumed.exr
check "uninterrupted render" 0 "$tide" render "${scene[@]}" --spp $spp --out term-full.exr
same "resumed after SIGTERM = uninterrupted" term-resumed.exr term-full.exr
exit $fail
