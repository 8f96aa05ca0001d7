<!-- Mitsuba's principal_point_offset_x/y: the conductors scene seen through a shifted principal
     point ($ppx, 0.1 of the film; the control moves x by 0.005). -->
<scene version="3.0.0">
    <default name="ppx" value="0.15"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <float name="principal_point_offset_x" value="$ppx"/>
        <float name="principal_point_offset_y" value="0.1"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.8, 0.8"/>
                <rgb name="color1" value="0.1, 0.1, 0.1"/>
                <transform name="to_uv"><scale x="6" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.1" y="0.3" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="conductor">
            <rgb name="eta" value="1.2, 0.9, 0.6"/>
            <float name="k" value="3.0"/>
        </bsdf>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="1.0, 0.95, 0.9"/>
    </emitter>
</scene>
