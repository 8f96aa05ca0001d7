<?xml version="1.0" encoding="utf-8"?>
<!-- Textured scene: a floor with a checkerboard texture (8 x 8 repeats through to_uv), a
     bitmap (textures/tiles.png, made by textures/make-textures.sh; its red square marks the
     top-left corner, v = 0; Mitsuba's rectangle has v = 0 along its bottom edge, so the image
     stands upside down there, as it does in Mitsuba) on an upright rectangle, a modified-Phong sphere whose diffuse
     colour is the same bitmap, lit by one point light and a faint sky. Geometry: Mitsuba's
     built-in rectangle and sphere shapes, placed by hand. -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 6" target="0, 0.9, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="384"/>
            <integer name="height" value="256"/>
        </film>
    </sensor>
    <texture type="bitmap" id="tiles">
        <string name="filename" value="textures/tiles.png"/>
    </texture>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="5" y="5"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.7, 0.7, 0.7"/>
                <rgb name="color1" value="0.15, 0.15, 0.15"/>
                <transform name="to_uv">
                    <scale x="8" y="8"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <translate x="-1.4" y="1.2" z="-1"/>
        </transform>
        <bsdf type="diffuse">
            <ref name="reflectance" id="tiles"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="0.8" z="0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="phong">
            <ref name="diffuse_reflectance" id="tiles"/>
            <rgb name="specular_reflectance" value="0.08, 0.08, 0.08"/>
            <float name="exponent" value="60"/>
        </bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="1" y="4" z="3"/>
        <rgb name="intensity" value="30, 30, 30"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.1, 0.12"/>
    </emitter>
</scene>
