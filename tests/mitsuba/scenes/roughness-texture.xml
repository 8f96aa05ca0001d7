<!-- Textured roughness (Mitsuba's alpha as a texture, its scalar lookup): a GGX copper sphere
     whose alpha is the tile bitmap's luminance (scenes/textures/tiles.png), a Beckmann gold
     sphere whose alpha is a checkerboard (0.05 and $c1 = 0.4), and a rough glass sphere with a
     checkerboard alpha in front. A floor, a ceiling light, a light behind the camera (its highlights show the
     roughness) and a dim sky. The control makes the
     gold's rough squares smoother (0.4 -> 0.36). -->
<scene version="3.0.0">
    <default name="c0" value="0.05"/>
    <default name="c1" value="0.4"/>
    <default name="g1" value="0.3"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, -0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <texture type="bitmap" id="tiles">
        <string name="filename" value="../../../scenes/textures/tiles.png"/>
        <transform name="to_uv"><scale x="2" y="2"/></transform>
    </texture>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-0.6"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale value="0.8"/><rotate x="1" angle="90"/><translate y="2.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- a light behind the camera, for highlights -->
        <transform name="to_world">
            <scale value="1"/><lookat origin="0.5, 2.5, 6" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.65" y="0" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <string name="distribution" value="ggx"/>
            <ref name="alpha" id="tiles"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.65" y="0" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <texture type="checkerboard" name="alpha">
                <rgb name="color0" value="$c0"/>
                <rgb name="color1" value="$c1"/>
                <transform name="to_uv"><scale x="4" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.35" z="1"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughdielectric">
            <texture type="checkerboard" name="alpha">
                <rgb name="color0" value="0.1"/>
                <rgb name="color1" value="$g1"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
</scene>
