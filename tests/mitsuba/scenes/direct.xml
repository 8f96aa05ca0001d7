<!-- Mitsuba's direct integrator: a white room lit by an area light in its ceiling, a rough
     conductor and a diffuse sphere. Direct light only (path tracing would add the walls'
     interreflections); two emitter samples and one BSDF sample per hit, combined by MIS.
     The light's radiance is $le (the control brightens it). -->
<scene version="3.0.0">
    <default name="le" value="8"/>
    <integrator type="direct">
        <integer name="emitter_samples" value="2"/>
        <integer name="bsdf_samples" value="1"/>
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
        <emitter type="area"><rgb name="radiance" value="$le"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="-0.6" z="-0.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <float name="alpha" value="0.25"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.45" y="-0.65" z="0.25"/>
        <float name="radius" value="0.35"/>
        <ref id="white"/>
    </shape>
</scene>
