<?xml version="1.0" encoding="utf-8"?>
<!-- Veach-style multiple importance sampling scene (after Veach's thesis, fig. 9.2, and the
     "veach-mis" scenes of Bitterli's and pbrt's collections; the geometry here is Tide's own):
     four glossy plates of rising roughness (GGX alpha 0.01, 0.03, 0.08, 0.2, front to back),
     each turned so that it mirrors the row of lights into the camera, and four spherical lights
     of falling size and rising power (radius 0.9, 0.3, 0.1, 0.0333; power 32, 53, 79, 110 W).
     Smooth plates favour BRDF sampling, rough plates with small lights favour light sampling.
     The plate matrices were computed from the plate centres and the bisector of the directions
     to the camera and to the light row. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="384"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="28"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="0, 2, 15" target="0, -1, 1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="256"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="backdrop">
        <rgb name="reflectance" value="0.2, 0.2, 0.2"/>
    </bsdf>

    <!-- Plates: the unit rectangle scaled to 8 x 1.1 and placed by matrix. -->
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="4, 0, 0, 0, 0, 0.199915, 0.931601, -1.8, 0, -0.512381, 0.363481, 3.2, 0, 0, 0, 1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.01"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="4, 0, 0, 0, 0, 0.249891, 0.890824, -1.1, 0, -0.489953, 0.454348, 1.7, 0, 0, 0, 1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.03"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="4, 0, 0, 0, 0, 0.300333, 0.837746, -0.35, 0, -0.46076, 0.546061, 0.3, 0, 0, 0, 1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.08"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="4, 0, 0, 0, 0, 0.353094, 0.766714, 0.5, 0, -0.421693, 0.641989, -1, 0, 0, 0, 1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.2"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>

    <!-- Backdrop: a floor and a back wall. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="10" y="10"/>
            <rotate x="1" angle="-90"/>
            <translate y="-2.6"/>
        </transform>
        <ref id="backdrop"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="10" y="6"/>
            <translate y="3.4" z="-4"/>
        </transform>
        <ref id="backdrop"/>
    </shape>

    <!-- Lights: radiance x 4 pi^2 r^2 = power. -->
    <shape type="sphere">
        <point name="center" x="-3.75" y="6.5" z="-1.5"/>
        <float name="radius" value="0.9"/>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.25" y="6.5" z="-1.5"/>
        <float name="radius" value="0.3"/>
        <emitter type="area">
            <rgb name="radiance" value="15, 15, 15"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.25" y="6.5" z="-1.5"/>
        <float name="radius" value="0.1"/>
        <emitter type="area">
            <rgb name="radiance" value="200, 200, 200"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.75" y="6.5" z="-1.5"/>
        <float name="radius" value="0.0333"/>
        <emitter type="area">
            <rgb name="radiance" value="2500, 2500, 2500"/>
        </emitter>
    </shape>

    <!-- A faint sky, so the backdrop is not black. -->
    <emitter type="constant">
        <rgb name="radiance" value="0.03, 0.03, 0.03"/>
    </emitter>
</scene>
