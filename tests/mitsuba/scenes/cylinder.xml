<!-- Mitsuba's cylinder: an open tube from p0 to p1. A checkerboard tube on a tilted axis (its uv
     frame is Mitsuba's coordinate_system around the axis), open towards the camera so its
     inside (the back of a one-sided diffuse: black) shows, and a twosided copper tube standing
     on the floor, whose inside is lit. The left tube's radius is $r (the control widens it). -->
<scene version="3.0.0">
    <default name="r" value="0.35"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.3, 1.2, 4" target="0, -0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale value="0.7"/><rotate x="1" angle="90"/><translate x="0.3" y="2.2" z="0.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="-1.2" y="-0.6" z="-0.6"/>
        <point name="p1" x="-0.4" y="0.4" z="0.6"/>
        <float name="radius" value="$r"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.7, 0.2"/>
                <rgb name="color1" value="0.1, 0.3, 0.7"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <float name="radius" value="0.4"/>
        <transform name="to_world">
            <scale value="1.1"/><rotate x="1" angle="-70"/><translate x="0.7" y="-1"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.15"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
