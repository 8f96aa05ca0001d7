<!-- cornell-scale-1e-3: ../cornell-box.xml with every shape and the camera scaled by 1e-3 about the origin. It must render as the original
     within noise (tests/hard_test.cpp). Derived from ../cornell-box.xml (its shapes with a to_world each). -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <sensor type="perspective">
        <float name="fov" value="39.3076477"/>
        <string name="fov_axis" value="y"/>
        <float name="near_clip" value="1e-05"/>
        <float name="far_clip" value="10.0"/>
        <transform name="to_world">
            <lookat origin="0.278, 0.273, -0.8" target="0.278, 0.273, -0.7000000000000001" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf>
    <shape type="obj">
        <string name="filename" value="../cornell-box/0-white.obj"/>
        <transform name="to_world">
            <scale value="0.001"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/1-green.obj"/>
        <transform name="to_world">
            <scale value="0.001"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.14, 0.45, 0.091"/></bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/2-red.obj"/>
        <transform name="to_world">
            <scale value="0.001"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.63, 0.065, 0.05"/></bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/3-light.obj"/>
        <transform name="to_world">
            <scale value="0.001"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.78, 0.78, 0.78"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="17, 12, 4"/></emitter>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/4-white.obj"/>
        <transform name="to_world">
            <scale value="0.001"/>
        </transform>
        <ref id="white"/>
    </shape>
</scene>
