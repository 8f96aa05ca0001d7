<!-- Rough plastics under a constant sky and a point light, over a checkerboard: Mitsuba's
     default distribution (no distribution: Beckmann; $dist, which a control sets to ggx), a
     GGX coat with nonlinear internal scattering, and a rougher Beckmann coat on a dense
     medium. Their bases are lit through the coat's tabulated rough transmittance. -->
<scene version="3.0.0">
    <default name="dist" value="beckmann"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 5" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.7, 0.7, 0.7"/>
                <rgb name="color1" value="0.2, 0.2, 0.2"/>
                <transform name="to_uv"><scale x="6" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.7, 0.15, 0.1"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="roughplastic">
            <string name="distribution" value="ggx"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/>
            <float name="alpha" value="0.1"/>
            <boolean name="nonlinear" value="true"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.1" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="roughplastic">
            <string name="distribution" value="$dist"/>
            <rgb name="diffuse_reflectance" value="0.8, 0.8, 0.3"/>
            <float name="alpha" value="0.4"/>
            <string name="int_ior" value="diamond"/>
        </bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="2" y="4" z="3"/>
        <rgb name="intensity" value="20, 20, 20"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.6, 0.6, 0.6"/>
    </emitter>
</scene>
