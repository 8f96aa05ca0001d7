#!/bin/sh
# Regenerates the procedural textures of scenes/ with OpenImageIO's oiiotool (Debian's
# openimageio-tools): the tile texture of textured.xml (a red square marks the top-left corner,
# where v = 0) and the sky map of env-lit.xml (a gradient and a small bright sun).
set -e
cd "$(dirname "$0")"
oiiotool --pattern checker:width=8:height=8:color1=0.9,0.85,0.7:color2=0.15,0.2,0.35 64x64 3 \
    --fill:color=0.8,0.1,0.1 16x16+8+8 -d uint8 -o tiles.png
oiiotool --pattern fill:top=1.1,1.2,1.5:bottom=0.25,0.22,0.18 128x64 3 \
    --fill:color=60,55,45 3x3+40+14 -d half -o sky.exr
