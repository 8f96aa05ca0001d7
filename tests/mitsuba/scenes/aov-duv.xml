<!-- Mitsuba's aov integrator's uv partials duv_dx and duv_dy (docs/numerics.md, "The aov
     integrator"): Mitsuba intersects the camera ray's differentials (the next pixel's rays,
     scaled by 1 / sqrt(spp) of the render) with the hit's tangent plane and solves for the uv
     change, so the values depend on the samples per pixel: the references are rendered in
     passes of 488 samples, Tide's samples at 64 x 64 (tests/mitsuba/cases.txt). A tilted PLY
     square whose uvs run to 40 and 25 (assets/uv-quad.ply: large partials), a rectangle floor,
     a sphere and a back wall, beside dp_du, uv and depth and the image of a nested path
     integrator. Every camera ray hits something: where one misses, Mitsuba's partials are NaN
     (0 / 0 from its zeroed interaction), Tide's 0. The control turns the square 3 degrees
     further. -->
<scene version="3.0.0">
    <default name="a" value="35"/>
    <integrator type="aov">
        <string name="aovs" value="ux:duv_dx,uy:duv_dy,du:dp_du,uv:uv,dd:depth"/>
        <integrator type="path" name="img">
            <integer name="max_depth" value="2"/>
        </integrator>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.0, 5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="ply">
        <string name="filename" value="assets/uv-quad.ply"/>
        <transform name="to_world">
            <scale value="0.9"/>
            <rotate y="1" angle="$a"/>
            <rotate x="1" angle="-20"/>
            <translate x="-0.5" y="0.3" z="0"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2.5"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.8"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.45, 0.4"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="-0.2" z="0.4"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="8"/>
            <translate z="-3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.4, 0.45"/></bsdf>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.8, 0.9, 1.0"/>
    </emitter>
</scene>
