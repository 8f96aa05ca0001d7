<!-- Mitsuba's projector: a 24 x 16 image (tests/mitsuba/scenes/assets/slide.png) cast from
     above and in front onto a floor, a back wall and a sphere, with a 40 degree field of view
     on x (the control widens it by 5%) and a scale of 3; a dim sky lights the rest. -->
<scene version="3.0.0">
    <default name="fov" value="40"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4.5" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.05"/></emitter>
    <emitter type="projector">
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="assets/slide.png"/>
        </texture>
        <float name="scale" value="3"/>
        <float name="fov" value="$fov"/>
        <transform name="to_world">
            <lookat origin="0.8, 2.5, 2.5" target="0, 0.2, -0.5" up="0, 1, 0"/>
        </transform>
    </emitter>
    <bsdf type="twosided" id="white">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </bsdf>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- back wall -->
        <transform name="to_world"><scale value="3"/><translate y="1" z="-1.5"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.6"/></bsdf>
    </shape>
</scene>
