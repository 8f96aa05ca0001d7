<?xml version="1.0" encoding="utf-8"?>
<!-- Tubes (Tide's own composition): five open tubes (Mitsuba's cylinder) on a floor tiled with a
     mirror-wrapped bitmap, under a rectangular area light and a dim sky: smooth copper, rough
     aluminium (anisotropic GGX), plastic, and two diffuse tubes, the left one twosided (its
     inside lit) and the right one bare (its inside is its back: black, as in Mitsuba). Every
     plugin here is Mitsuba 3's. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="384"/>
    <path value="textures"/>
    <sensor type="perspective">
        <float name="fov" value="46"/>
        <transform name="to_world">
            <lookat origin="0, 3.2, 6.6" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="256"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.15, 0.18, 0.25"/></emitter>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale x="1.2" y="0.6"/><rotate x="1" angle="90"/><translate x="0.5" y="3" z="0.8"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/><translate y="-0.5"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="tiles.png"/>
                <string name="wrap_mode" value="mirror"/>
                <transform name="to_uv"><scale value="5"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="-2" y="-0.5" z="0"/>
        <point name="p1" x="-2" y="0.7" z="0.3"/>
        <float name="radius" value="0.3"/>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.7, 0.3"/></bsdf>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="-1" y="-0.5" z="-0.6"/>
        <point name="p1" x="-1" y="1.0" z="-0.6"/>
        <float name="radius" value="0.3"/>
        <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
    </shape>
    <shape type="cylinder">
        <transform name="to_world">
            <scale value="0.3"/><rotate x="1" angle="-90"/><translate y="-0.5" z="0.2"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="1" y="-0.5" z="-0.5"/>
        <point name="p1" x="1" y="1.2" z="-0.5"/>
        <float name="radius" value="0.3"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.7, 0.15, 0.1"/>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="2" y="-0.5" z="0"/>
        <point name="p1" x="2" y="0.7" z="0.3"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.75"/></bsdf>
    </shape>
</scene>
