<!-- Mitsuba's aov integrator's surface derivatives dp_du and dp_dv (docs/numerics.md, "The aov
     integrator"), beside depth, uv and shape_index and the image of a nested path integrator
     "img": a floor (a rectangle scaled by $s: dp/du = 2 $s along its x), the bent PLY strip
     whose uv density varies along it (tests/mitsuba/scenes/assets/strip.ply), a cube, and a
     sphere turned by to_world (Mitsuba's sphere parameterization in its own frame, turned
     with it), each with one plain BSDF (Mitsuba numbers shapes in the order it creates them).
     With dp_du or dp_dv the requested types share the AOV sums' real channels (Tide's packed
     layout, kernels/shared/aov.h). The control makes the floor 2% larger. -->
<scene version="3.0.0">
    <default name="s" value="2.5"/>
    <integrator type="aov">
        <string name="aovs" value="du:dp_du,dv:dp_dv,dd:depth,uv:uv,si:shape_index"/>
        <integrator type="path" name="img">
            <integer name="max_depth" value="3"/>
        </integrator>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="$s"/>
            <rotate x="1" angle="-90"/>
            <rotate y="1" angle="25"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.45, 0.4"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/strip.ply"/>
        <transform name="to_world">
            <scale value="1.2"/>
            <translate x="-0.9" y="-0.55" z="0.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <transform name="to_world">
            <rotate x="1" angle="50"/>
            <rotate z="1" angle="30"/>
            <scale value="0.55"/>
            <translate x="0.85" y="0.0" z="0.3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate y="1" angle="30"/>
            <translate x="0.1" y="-0.25" z="-1.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.8, 0.9, 1.0"/>
    </emitter>
</scene>
