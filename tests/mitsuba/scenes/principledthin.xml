<!-- Mitsuba's principledthin: two sheets before a checkerboard wall, lit by an area light in
     front and one behind them, and a dim sky:
     - left, seen from its back: a leaf-like sheet, diff_trans $dt, sheen 0.5, roughness 0.6,
       flatness 0.3;
     - right: a glossy see-through sheet, spec_trans $st (0.7; the control perturbs it), eta
       1.3, roughness $tr (0.3), spec_tint 0.5, anisotropic 0.5 (facing +z, where Tide's and
       Mitsuba's frames agree), the wall seen through it. -->
<scene version="3.0.0">
    <default name="dt" value="1.2"/>
    <default name="st" value="0.7"/>
    <default name="tr" value="0.3"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0.3, 4.5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="2"/>
            <translate y="0.5" z="-1.2"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.75, 0.7, 0.6"/>
                <rgb name="color1" value="0.1, 0.2, 0.3"/>
                <transform name="to_uv"><scale x="8" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.65" y="0.8"/>
            <rotate y="1" angle="160"/>
            <translate x="-0.75" y="0.1"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.35, 0.7, 0.2"/>
            <float name="roughness" value="0.6"/>
            <float name="diff_trans" value="$dt"/>
            <float name="sheen" value="0.5"/>
            <float name="flatness" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.65" y="0.8"/>
            <translate x="0.75" y="0.1" z="0.2"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.9, 0.8, 0.7"/>
            <float name="roughness" value="$tr"/>
            <float name="spec_trans" value="$st"/>
            <float name="eta" value="1.3"/>
            <float name="spec_tint" value="0.5"/>
            <float name="anisotropic" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="0.6"/>
            <rotate x="1" angle="70"/>
            <translate y="2.2" z="2.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="2.5, 2.5, 2.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.8"/>
            <rotate x="1" angle="100"/>
            <translate y="1.8" z="-0.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="3, 3, 3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.25, 0.25"/></emitter>
</scene>
