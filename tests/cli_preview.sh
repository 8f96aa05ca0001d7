#!/usr/bin/env bash
# A bare mesh renders as a preview (issue 19): scenes/ply-demo.ply alone (no emitter) is framed
# from its bounds (printed) and lit by a uniform white environment (printed, stored as
# tide:preview_radiance; --no-preview-light is in the render identity, tide:preview_light, so
# merge refuses to add a lit part to an unlit one); with --no-preview-light it
# renders black with a warning on stderr, as does any scene without an emitter (an XML scene
# too). A mesh that brings its own light (scenes/obj-demo.obj, emissive MTL) gets no preview
# light and no warning. Usage: cli_preview.sh path/to/tide source-dir
set -u
source "$(dirname "$0")/cli_lib.sh"
scenes=$(realpath "$2")/scenes
cd "$tmp" || exit 1
small=(--spp 2 --width 16 --height 16)

mean() {  # the mean radiance tide render printed in $tmp/out
    sed -n 's/.*mean radiance \([^ ]*\) .*/\1/p' "$tmp/out"
}

check "bare PLY with the preview light" 0 "$tide" render "$scenes/ply-demo.ply" "${small[@]}" \
    --out lit.exr
m=$(mean)
grep -q "^mesh ply-demo.ply: bounds (-1, -1, -1) to (1, 1, 1); camera at" out ||
    { echo "FAIL the framing is not printed:"; cat out; fail=1; }
grep -q "^preview light: a uniform white environment (constant, radiance 1)" out ||
    { echo "FAIL the preview light is not printed:"; cat out; fail=1; }
grep -q "warning" err && { echo "FAIL a warning with the preview light:"; cat err; fail=1; }
python3 -c "import sys; sys.exit(0 if float('$m') > 0.1 else 1)" ||
    { echo "FAIL lit mean radiance $m (want > 0.1)"; fail=1; }
echo "ok   lit mean radiance $m"

check "bare PLY with --no-preview-light" 0 "$tide" render "$scenes/ply-demo.ply" "${small[@]}" \
    --no-preview-light --out dark.exr
[[ $(mean) == 0 ]] || { echo "FAIL dark mean radiance $(mean) (want 0)"; fail=1; }
grep -q "preview light:" out && { echo "FAIL a preview light was printed:"; cat out; fail=1; }
grep -q "^tide: warning: .*ply-demo.ply has no emitter (--no-preview-light): the image will be black$" err ||
    { echo "FAIL no black-image warning:"; cat err; fail=1; }
echo "ok   dark mean radiance 0, warned: $(cat err)"

# The light is part of the render's identity, stored in the EXR.
oiiotool --info -v lit.exr | grep -q 'tide:preview_radiance: "1' ||
    { echo "FAIL lit.exr has no tide:preview_radiance"; fail=1; }
check "merge refuses lit and unlit parts" 1 "$tide" merge lit.exr dark.exr -o m.exr
grep -q 'tide:preview_light is "auto" in lit.exr but "off" in dark.exr' err ||
    { echo "FAIL merge does not name tide:preview_light:"; cat err; fail=1; }

# Lit parts merge, bit for bit the whole render.
check "lit part [0,1)" 0 "$tide" render "$scenes/ply-demo.ply" "${small[@]:2}" --samples 0:1 \
    --quiet --out p0.exr
check "lit part [1,2)" 0 "$tide" render "$scenes/ply-demo.ply" "${small[@]:2}" --samples 1:2 \
    --quiet --out p1.exr
check "merge lit parts" 0 "$tide" merge p0.exr p1.exr -o merged.exr
same "lit parts merged = the lit render" merged.exr lit.exr

check "XML scene without an emitter" 0 "$tide" render "$scenes/hard/no-light.xml" "${small[@]}" \
    --quiet --out nolight.exr
grep -q "^tide: warning: .*no-light.xml has no emitter: the image will be black$" err ||
    { echo "FAIL no black-image warning for the XML scene:"; cat err; fail=1; }

check "OBJ with an emissive MTL" 0 "$tide" render "$scenes/obj-demo.obj" "${small[@]}" \
    --out obj.exr
grep -q "preview light:" out && { echo "FAIL obj-demo got a preview light"; fail=1; }
grep -q "warning" err && { echo "FAIL obj-demo warned:"; cat err; fail=1; }
check "cornell: no warning" 0 "$tide" render cornell "${small[@]}" --quiet --out box.exr
[[ -s err ]] && { echo "FAIL cornell printed on stderr:"; cat err; fail=1; }
exit $fail
