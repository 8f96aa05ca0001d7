<!-- A sphere's texture frame: two checkerboard spheres and a bitmap one, turned by their
     to_world (Mitsuba's uv is (phi / 2 pi, theta / pi) about the sphere's own z), lit by a
     constant sky and a point light. The left sphere turns $angle degrees about x (the control
     turns it 5 more). -->
<scene version="3.0.0">
    <default name="angle" value="60"/>
    <path value="../../../scenes/textures"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0.5, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.6"/></emitter>
    <emitter type="point">
        <point name="position" x="2" y="3" z="4"/>
        <rgb name="intensity" value="12"/>
    </emitter>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world">
            <rotate x="1" angle="$angle"/><rotate y="1" angle="20"/><translate x="-1.3"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.9, 0.8, 0.2"/>
                <rgb name="color1" value="0.1, 0.2, 0.6"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world">
            <rotate z="1" angle="35"/><rotate x="1" angle="-50"/><translate y="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="tiles.png"/>
                <transform name="to_uv"><scale x="3" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world"><rotate y="1" angle="70"/><translate x="1.3"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.3, 0.3"/>
                <rgb name="color1" value="0.9"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
</scene>
