<!-- Mitsuba's moment integrator, the usual wrapper of a reference render: a path integrator
     named "pt" (the layers pt and m2_pt) of depth $depth inside it (the control shortens it),
     in a white room lit by an area light in its ceiling, with a glass and a diffuse sphere. -->
<scene version="3.0.0">
    <default name="depth" value="4"/>
    <integrator type="moment">
        <integrator type="path" name="pt">
            <integer name="max_depth" value="$depth"/>
        </integrator>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.6" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- ceiling -->
        <transform name="to_world"><rotate x="1" angle="90"/><translate y="1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- back wall -->
        <transform name="to_world"><translate z="-1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- left wall, red -->
        <transform name="to_world"><rotate y="1" angle="90"/><translate x="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.2, 0.15"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- right wall, green -->
        <transform name="to_world"><rotate y="1" angle="-90"/><translate x="1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale value="0.35"/><rotate x="1" angle="90"/><translate y="0.99"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="-0.6" z="-0.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.45" y="-0.65" z="0.25"/>
        <float name="radius" value="0.35"/>
        <ref id="white"/>
    </shape>
</scene>
