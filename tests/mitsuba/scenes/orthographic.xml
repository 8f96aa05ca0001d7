<!-- Mitsuba's orthographic sensor: parallel rays from an image plane 2 x $half wide (its
     to_world's scale), looking down at two diffuse spheres on a checkerboard under a sphere light and a
     constant sky. The control widens the view. -->
<scene version="3.0.0">
    <default name="half" value="2.2"/>
    <sensor type="orthographic">
        <transform name="to_world">
            <scale x="$half" y="$half"/>
            <lookat origin="3, 4, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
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
                <rgb name="color0" value="0.8, 0.8, 0.8"/>
                <rgb name="color1" value="0.2, 0.3, 0.1"/>
                <transform name="to_uv"><scale x="8" y="8"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.1" z="0.3"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.2, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.0" z="-0.5"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1" y="3" z="1"/>
        <float name="radius" value="0.8"/>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.3"/>
    </emitter>
</scene>
