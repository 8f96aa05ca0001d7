<!-- Mitsuba's principled on four spheres before an anisotropic wall, under a rectangular area
     light and a dim sky:
     - a tinted metal (metallic 0.85, spec_tint 0.5, roughness 0.3);
     - sheen $sh (1) tinted towards a red base, flatness 0.3, roughness 0.8;
     - a blue base under clearcoat $cc, clearcoat_gloss 0.85;
     - mostly transmissive (spec_trans 0.9, eta 1.45, roughness 0.2): light reaches the floor
       through it;
     and the wall facing +z (where Tide's shading frame and Mitsuba's dp/du frame agree): an
     anisotropic half metal (anisotropic 0.8, roughness $wr: the control perturbs it, specular
     0.6) whose base_color is a checkerboard. $sh and $wm (the sheen and the wall's metallic)
     are for trying other controls. -->
<scene version="3.0.0">
    <default name="cc" value="0.8"/>
    <default name="wr" value="0.45"/>
    <default name="sh" value="1"/>
    <default name="wm" value="0.5"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="46"/>
        <transform name="to_world">
            <lookat origin="0, 0.6, 5" target="0, 0.05, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.55, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="2"/>
            <translate y="0.8" z="-1"/>
        </transform>
        <bsdf type="principled">
            <texture type="checkerboard" name="base_color">
                <rgb name="color0" value="0.8, 0.75, 0.7"/>
                <rgb name="color1" value="0.2, 0.35, 0.3"/>
                <transform name="to_uv"><scale x="6" y="4"/></transform>
            </texture>
            <float name="metallic" value="$wm"/>
            <float name="roughness" value="$wr"/>
            <float name="anisotropic" value="0.8"/>
            <float name="specular" value="0.6"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.5" y="-0.15" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.9, 0.6, 0.3"/>
            <float name="metallic" value="0.85"/>
            <float name="spec_tint" value="0.5"/>
            <float name="roughness" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="-0.15" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.6, 0.15, 0.2"/>
            <float name="roughness" value="0.8"/>
            <float name="sheen" value="$sh"/>
            <float name="sheen_tint" value="0.6"/>
            <float name="flatness" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="-0.15" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.1, 0.25, 0.7"/>
            <float name="roughness" value="0.6"/>
            <float name="clearcoat" value="$cc"/>
            <float name="clearcoat_gloss" value="0.85"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="-0.15" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.95, 0.9, 0.8"/>
            <float name="spec_trans" value="0.9"/>
            <float name="eta" value="1.45"/>
            <float name="roughness" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1"/>
            <rotate x="1" angle="90"/>
            <translate y="2.6" z="2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="3, 3, 3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.35, 0.35, 0.35"/></emitter>
</scene>
