<!-- Interpolated normals far from the geometric normal: a plane (bent-normals.obj) whose vertex normals lean 80 degrees, in a constant sky of radiance 1, seen from above. Under Tide's shading-normal rule (kernels/shared/shade_common.h, --shading-normals tide) no light leaks below the geometric surface (nothing above albedo x 1 = 0.5) and no black fringes (every pixel lit); under Mitsuba's, this file's default, a pixel is 0.5 where the viewer is above the leaning normals' horizon and black where it is below (as Mitsuba 3 renders it). -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world">
            <lookat origin="0.2, -0.4, 3" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
        </film>
    </sensor>
    <shape type="obj">
        <string name="filename" value="bent-normals.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
</scene>
