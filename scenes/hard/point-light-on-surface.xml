<!-- A point light on a surface: a point light at (0.3, 0, 0.2) on the floor y = 0 (a rotated rectangle, so its y is 0 only to rounding) in front of a wall z = -1. Direct light only (max_depth 2): the floor gets none (it sees the light at 90 degrees), the wall I cos / r^2 x albedo / pi; no NaN, no Inf. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 3" target="0, 0, -0.5" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="2"/>
        </transform>
        <bsdf type="diffuse"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2"/>
            <translate z="-1"/>
        </transform>
        <bsdf type="diffuse"/>
    </shape>
    <emitter type="point">
        <point name="position" x="0.3" y="0" z="0.2"/>
        <rgb name="intensity" value="5, 5, 5"/>
    </emitter>
</scene>
