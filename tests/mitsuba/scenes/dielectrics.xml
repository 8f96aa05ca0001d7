<!-- Named indices of refraction: a diamond sphere and a plastic sphere on water's index with
     Mitsuba's nonlinear internal scattering, over a checkerboard under a constant sky, and
     Mitsuba's default field of view (no fov: a 50 mm lens on a 36 x 24 mm film). The plastic's
     colour is $kd (the control darkens it). -->
<scene version="3.0.0">
    <default name="kd" value="0.2,0.5,0.8"/>
    <sensor type="perspective">
        <transform name="to_world">
            <lookat origin="0, 1.5, 5" target="0, 0.3, 0" up="0, 1, 0"/>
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
                <rgb name="color0" value="0.8, 0.6, 0.2"/>
                <rgb name="color1" value="0.1, 0.2, 0.4"/>
                <transform name="to_uv"><scale x="8" y="8"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.2" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="diamond"/>
            <string name="ext_ior" value="air"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.2" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="$kd"/>
            <string name="int_ior" value="water"/>
            <boolean name="nonlinear" value="true"/>
        </bsdf>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="1"/>
    </emitter>
</scene>
