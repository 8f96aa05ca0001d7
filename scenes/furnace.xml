<?xml version="1.0" encoding="utf-8"?>
<!-- White furnace (the built-in scene "furnace"): the camera inside an analytic unit sphere
     whose inside emits radiance 1 and reflects with Lambertian albedo $albedo. Every pixel
     converges to 1 / (1 - albedo) (5 at the default 0.8), less the paths cut at max_depth:
     (1 - albedo^max_depth) / (1 - albedo). Geometry: one sphere, written by hand. -->
<scene version="3.0.0">
    <default name="albedo" value="0.8"/>
    <default name="spp" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="256"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="sphere">
        <float name="radius" value="1"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse">
            <float name="reflectance" value="$albedo"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
