<!-- Bitmap wrap modes: the tile texture (scenes/textures/tiles.png) under a constant sky on two
     panels, its uv scaled past [0, 1]: the left one bilinear with wrap_mode $wrap (mirror; the
     control repeats), the right one nearest with clamp. -->
<scene version="3.0.0">
    <default name="wrap" value="mirror"/>
    <path value="../../../scenes/textures"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.7" y="1.3"/><translate x="-0.72"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="tiles.png"/>
                <string name="wrap_mode" value="$wrap"/>
                <transform name="to_uv"><scale x="2.3" y="1.7"/><translate x="-0.2" y="0.1"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.7" y="1.3"/><translate x="0.72"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="tiles.png"/>
                <string name="filter_type" value="nearest"/>
                <string name="wrap_mode" value="clamp"/>
                <transform name="to_uv"><scale x="1.6" y="1.4"/><translate x="-0.3" y="-0.2"/></transform>
            </texture>
        </bsdf>
    </shape>
</scene>
