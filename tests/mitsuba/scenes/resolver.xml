<!-- Mitsuba's file resolver and hide_emitters: the mesh is named without its directory, found
     through <path>; a sphere light the camera sees is hidden (black), its light is not. -->
<scene version="3.0.0">
    <default name="hide" value="true"/>
    <path value="assets"/>
    <integrator type="path">
        <boolean name="hide_emitters" value="$hide"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 5" target="0, -0.2, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="ply">
        <string name="filename" value="mesh.ply"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="1.3" z="0.5"/>
        <float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="20"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.2"/>
    </emitter>
</scene>
