<?xml version="1.0" encoding="utf-8"?>
<!-- A spot-lit still life (Tide's own composition): a spot light from the upper left and a low
     sun (directional) over a floor and a back wall; a Beckmann rough-plastic tube (Mitsuba's
     cylinder, open, its inside black: one-sided), a tiled sphere turned about two axes (its
     texture frame turns with it), a rough gold sphere, and a twosided panel seen from behind,
     all through a thin lens focused on the tiled sphere. Every plugin here is Mitsuba 3's. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="384"/>
    <path value="textures"/>
    <sensor type="thinlens">
        <float name="fov" value="38"/>
        <float name="aperture_radius" value="0.04"/>
        <float name="focus_distance" value="5.1"/>
        <transform name="to_world">
            <lookat origin="0.4, 1.6, 5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="256"/>
        </film>
    </sensor>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="-2.5, 4, 2.5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="60, 55, 45"/>
        <float name="cutoff_angle" value="28"/>
        <float name="beam_width" value="18"/>
    </emitter>
    <emitter type="directional">
        <vector name="direction" x="0.8" y="-0.35" z="-0.5"/>
        <rgb name="irradiance" value="0.5, 0.6, 0.8"/>
    </emitter>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-0.6"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.55, 0.5, 0.45"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- back wall -->
        <transform name="to_world"><scale x="6" y="3"/><translate y="2.4" z="-2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="-1.4" y="-0.6" z="-0.4"/>
        <point name="p1" x="-1.4" y="0.9" z="-0.2"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.15, 0.35, 0.7"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world">
            <rotate x="1" angle="55"/><rotate z="1" angle="25"/><translate y="0.0" z="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="tiles.png"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.3" y="-0.25" z="0.6"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
    <shape type="rectangle">  <!-- a panel turned away from the camera, shown by twosided -->
        <transform name="to_world">
            <scale x="0.5" y="0.7"/><rotate y="1" angle="150"/><translate x="1.7" y="0.4" z="-1"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.25, 0.2"/></bsdf>
        </bsdf>
    </shape>
</scene>
