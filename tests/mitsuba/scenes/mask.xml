<!-- Mask, constant opacity: a panel of mask $op (default 0.4) around a twosided red diffuse in
     front of the left of the scene, the right sphere a mask 0.6 around a bare rough gold (one
     of its crossings sees the inside of its back: black, as the bare conductor from behind),
     and the ceiling light a mask 0.5 around a white diffuse: the light emits through and is
     seen whole, and the floor lit through the panel. A dim constant sky (every sample counts,
     as in Mitsuba). Control: the panel's opacity 0.4 -> 0.5. -->
<scene version="3.0.0">
    <default name="op" value="0.4"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.5, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down, masked -->
        <transform name="to_world">
            <scale x="0.7" y="0.4"/><rotate x="1" angle="90"/><translate y="1.6" z="0.2"/>
        </transform>
        <bsdf type="mask">
            <float name="opacity" value="0.5"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf>
        </bsdf>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- the panel, turned a little toward the light -->
        <transform name="to_world">
            <scale x="0.55" y="0.7"/><rotate x="1" angle="-15"/><translate x="-0.6" y="-0.2" z="0.9"/>
        </transform>
        <bsdf type="mask">
            <float name="opacity" value="$op"/>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.25, 0.2"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.6" z="-0.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="-0.55" z="0.1"/>
        <float name="radius" value="0.45"/>
        <bsdf type="mask">
            <float name="opacity" value="0.6"/>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
