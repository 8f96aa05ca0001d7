<!-- Mitsuba's thinlens: three spheres at 3, 5 and 8 units, focused on the middle one
     ($focus), over a checkerboard under a constant sky; the near and far spheres and the floor
     blur. The control moves the focal plane. -->
<scene version="3.0.0">
    <default name="focus" value="5"/>
    <sensor type="thinlens">
        <float name="fov" value="40"/>
        <float name="aperture_radius" value="0.15"/>
        <float name="focus_distance" value="$focus"/>
        <transform name="to_world">
            <lookat origin="0, 0.6, 5" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="8"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.8, 0.8"/>
                <rgb name="color1" value="0.1, 0.1, 0.1"/>
                <transform name="to_uv"><scale x="16" y="16"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.8" y="0.0" z="2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.1" y="0.1" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.1, 0.3, 0.8"/>
                <rgb name="color1" value="0.9, 0.9, 0.2"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="0.3" z="-3"/>
        <float name="radius" value="0.8"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="1.0, 1.0, 1.0"/>
    </emitter>
</scene>
