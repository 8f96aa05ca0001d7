<!-- Rough glass (Mitsuba's roughdielectric) before a checkerboard wall and floor under a large
     rectangular area light and a dim constant sky: a sphere of Mitsuba's default distribution (Beckmann) with alpha
     0.2 and index $ior (a control perturbs it) in air, and a slab (a flattened cube) of GGX
     alpha 0.1, bk7 glass, whose transmission is tinted by specular_transmittance. Light reaches
     the floor and the wall through both, refracted twice; the light is large and dim so that
     those caustic paths stay within the render test's noise. -->
<scene version="3.0.0">
    <default name="ior" value="1.5"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.7, 0.7, 0.7"/>
                <rgb name="color1" value="0.15, 0.2, 0.3"/>
                <transform name="to_uv"><scale x="8" y="8"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate z="-1.2"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.85, 0.65, 0.3"/>
                <rgb name="color1" value="0.05, 0.2, 0.05"/>
                <transform name="to_uv"><scale x="16" y="16"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.75" y="0.15" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <float name="alpha" value="0.2"/>
            <float name="int_ior" value="$ior"/>
            <string name="ext_ior" value="air"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.5" y="0.6" z="0.07"/>
            <rotate y="1" angle="25"/>
            <translate x="0.85" y="0.1" z="0.3"/>
        </transform>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.1"/>
            <string name="int_ior" value="bk7"/>
            <rgb name="specular_transmittance" value="0.9, 0.75, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1.0"/>
            <rotate x="1" angle="90"/>
            <translate x="0.3" y="2.6" z="1.6"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="3, 3, 3"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.3, 0.3"/>
    </emitter>
</scene>
