<!-- The camera inside an object: inside a closed diffuse cube (Mitsuba's cube, 12 triangles), with a point light and a bright sky outside. No light gets in: exactly black. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="90"/>
        <transform name="to_world">
            <lookat origin="0.3, -0.2, 0.1" target="1, 0.5, -2" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
        </film>
    </sensor>
    <shape type="cube">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.9, 0.9"/></bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="0" y="3" z="0"/>
        <rgb name="intensity" value="100, 100, 100"/>
    </emitter>
    <emitter type="constant"><rgb name="radiance" value="5, 5, 5"/></emitter>
</scene>
