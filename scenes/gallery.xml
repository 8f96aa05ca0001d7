<?xml version="1.0" encoding="utf-8"?>
<!-- Material gallery (the built-in scene "gallery"): the back row is the Blinn-Phong
     microfacet BRDF of the lecture (Bikker, "BRDFs", docs/brdfs.md) on gold at exponents 1,
     10, 50, 500, 50000; the front row one sphere per model (Lambert, mirror, glass, modified
     Phong, GGX copper, anisotropic Beckmann aluminium, plastic, rough plastic), under one area
     light. Geometry: analytic spheres and Mitsuba's rectangle, written by hand to match
     host/scene/builtin.cpp. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="16"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="32"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="0, 4.2, -11.5" target="0, 0.9, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="768"/>
            <integer name="height" value="384"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="12" y="8"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.45, 0.45, 0.45"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="12" y="5"/>
            <rotate y="1" angle="180"/>
            <translate y="5" z="4"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.6"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="4" y="2.5"/>
            <rotate x="1" angle="90"/>
            <translate y="7" z="-0.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="5, 5, 5"/>
        </emitter>
    </shape>
    <!-- Back row: Blinn-Phong on gold, left to right. -->
    <shape type="sphere">
        <point name="center" x="4.4" y="1" z="1.5"/>
        <float name="radius" value="1"/>
        <bsdf type="blinnphong">
            <string name="material" value="Au"/>
            <float name="exponent" value="1"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.2" y="1" z="1.5"/>
        <float name="radius" value="1"/>
        <bsdf type="blinnphong">
            <string name="material" value="Au"/>
            <float name="exponent" value="10"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="1" z="1.5"/>
        <float name="radius" value="1"/>
        <bsdf type="blinnphong">
            <string name="material" value="Au"/>
            <float name="exponent" value="50"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.2" y="1" z="1.5"/>
        <float name="radius" value="1"/>
        <bsdf type="blinnphong">
            <string name="material" value="Au"/>
            <float name="exponent" value="500"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-4.4" y="1" z="1.5"/>
        <float name="radius" value="1"/>
        <bsdf type="blinnphong">
            <string name="material" value="Au"/>
            <float name="exponent" value="50000"/>
        </bsdf>
    </shape>
    <!-- Front row: one sphere per model. -->
    <shape type="sphere">
        <point name="center" x="5.25" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7, 0.2, 0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.75" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="conductor">
            <rgb name="specular_reflectance" value="1, 1, 1"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.25" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.75" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="phong">
            <rgb name="diffuse_reflectance" value="0.2, 0.3, 0.6"/>
            <rgb name="specular_reflectance" value="0.4, 0.4, 0.4"/>
            <float name="exponent" value="100"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.75" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.15"/>
            <string name="material" value="Cu"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.25" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.4"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.75" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.1, 0.5, 0.2"/>
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-5.25" y="0.65" z="-1.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.6, 0.5, 0.1"/>
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1"/>
            <float name="alpha" value="0.2"/>
            <string name="distribution" value="ggx"/>
        </bsdf>
    </shape>
</scene>
