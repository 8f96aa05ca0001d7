<!-- Null: Mitsuba's null BSDF, at which no ray scatters. The ceiling light is a rectangle with a
     null bsdf: the camera sees its radiance where the back wall lies behind it, and where nothing
     does (no environment) Mitsuba drops the sample: black. A null panel hangs between the light
     and the left sphere: shadow rays are blocked by it, BSDF-sampled paths cross it, so its
     "shadow" is filled, with more noise. Each crossing is a bounce toward max_depth $md (3): the
     floor in the panel's shadow seen through the panel needs a path of two crossings, one
     bounce too many, and stays black. Controls: the light 5 -> 5.4, max_depth 3 -> 4. -->
<scene version="3.0.0">
    <default name="le" value="5"/>
    <default name="md" value="3"/>
    <integrator type="path"><integer name="max_depth" value="$md"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.3, 4" target="0, 0.2, 0" up="0, 1, 0"/>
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
    <shape type="rectangle">  <!-- back wall, up to y = 1.4 -->
        <transform name="to_world"><scale x="2.5" y="1.2"/><translate y="0.2" z="-1.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down, null -->
        <transform name="to_world">
            <scale x="0.8" y="0.5"/><rotate x="1" angle="90"/><translate y="1.25" z="-0.1"/>
        </transform>
        <bsdf type="null"/>
        <emitter type="area"><rgb name="radiance" value="$le"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- the null panel over the left sphere -->
        <transform name="to_world">
            <scale value="0.45"/><rotate x="1" angle="90"/><translate x="-0.6" y="0.2" z="0.1"/>
        </transform>
        <bsdf type="null"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.55" z="0.1"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.65" y="-0.55" z="0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.2, 0.4, 0.8"/></bsdf>
    </shape>
</scene>
