<!-- Grazing shadow rays: a Lambertian plane of 32 x 32 quads (grid.obj: every shadow ray runs along shared edges and vertices) lit by a point light 1 degree above its horizon, 50 away. Direct light only: each pixel is albedo / pi x I cos / r^2 (no acne, no light lost to neighbouring triangles). -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, -1.2, 2.2" target="0, 0, 0" up="0, 0, 1"/>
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
        <string name="filename" value="grid.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="-49.9923848" y="0" z="0.872653549"/>
        <rgb name="intensity" value="100000, 100000, 100000"/>
    </emitter>
</scene>
