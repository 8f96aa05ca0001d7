<!-- The reference of tiny-light.xml: a point light of the tiny sphere's intensity, pi 0.25^2 1e6 = 196349.54, at its centre. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <!-- 2 atan(0.0125 / 0.035) in degrees, as the float the built-in computes -->
        <float name="fov" value="39.3076477"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="278, 273, -800" target="278, 273, -799" up="0, 1, 0"/>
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
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/1-green.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.14, 0.45, 0.091"/></bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/2-red.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.63, 0.065, 0.05"/></bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/3-light.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.78, 0.78, 0.78"/></bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cornell-box/4-white.obj"/>
        <ref id="white"/>
    </shape>
    <emitter type="point">
        <point name="position" x="278" y="450" z="279"/>
        <rgb name="intensity" value="196349.54, 196349.54, 196349.54"/>
    </emitter>
</scene>
