<!-- Mask, textured opacity: the left panel a mask whose opacity is a checkerboard (0.9 and $c1,
     default 0.15, 3 x 3 squares), the right one a mask whose opacity is the tile bitmap
     (scenes/textures/tiles.png: Mitsuba takes its luminance), both around a twosided diffuse,
     in front of a back wall, lit by a ceiling light out of view. No environment: where a path
     only crosses the panels and escapes past the wall, Mitsuba drops the sample. Control: the
     checkerboard's dark squares 0.15 -> 0.2. -->
<scene version="3.0.0">
    <default name="c1" value="0.15"/>
    <path value="../../../scenes/textures"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.2, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- back wall, narrower than the view -->
        <transform name="to_world"><scale x="1.3" y="1.2"/><translate y="0.2" z="-1.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.7, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale x="0.8" y="0.5"/><rotate x="1" angle="90"/><translate y="1.5" z="1.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- left panel: checkerboard opacity -->
        <transform name="to_world">
            <scale x="0.7" y="0.8"/><rotate y="1" angle="20"/><translate x="-0.85" y="0.05" z="0.4"/>
        </transform>
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="0.9"/>
                <float name="color1" value="$c1"/>
                <transform name="to_uv"><scale value="1.5"/></transform>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">  <!-- right panel: bitmap opacity -->
        <transform name="to_world">
            <scale x="0.7" y="0.8"/><rotate y="1" angle="-20"/><translate x="0.85" y="0.05" z="0.4"/>
        </transform>
        <bsdf type="mask">
            <texture type="bitmap" name="opacity">
                <string name="filename" value="tiles.png"/>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
</scene>
