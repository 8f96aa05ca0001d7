<!-- A thin dielectric pane (Mitsuba's thindielectric) standing in front of a checkerboard wall
     under a constant sky and a sphere light: it reflects 2F / (1 + F) of what meets it and lets
     the rest pass straight through. Its index is $ior (the control perturbs it). -->
<scene version="3.0.0">
    <default name="ior" value="1.5"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="2.5, 1.0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate z="-1.5"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.7, 0.6"/>
                <rgb name="color1" value="0.05, 0.1, 0.2"/>
                <transform name="to_uv"><scale x="6" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="1.2"/>
            <rotate y="1" angle="20"/>
        </transform>
        <bsdf type="thindielectric">
            <float name="int_ior" value="$ior"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2" y="2.5" z="2"/>
        <float name="radius" value="0.4"/>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.5"/>
    </emitter>
</scene>
