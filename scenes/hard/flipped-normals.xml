<!-- Back-facing shading normals: the plane of upright-normals.obj with every vertex normal pointing down. Tide's shading-normal rule (kernels/shared/shade_common.h, --shading-normals tide) turns them to the viewer's side: the image of upright-normals.xml, bit for bit. Under Mitsuba's, this file's default, the one-sided diffuse is seen below its shading horizon: black, as Mitsuba 3 renders it. -->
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
        <string name="filename" value="flipped-normals.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
</scene>
