<!-- Mitsuba's bumpmap: the height map textures/ridges.png (16 x 16, grey, bilinear: its gradient
     is constant per texel cell) times $scale, under a grazing point light and a dim sky, on
     - top left: a panel, bumpmap around roughplastic;
     - top right: a sphere, bumpmap around a one-sided diffuse, the map repeated 3 x 2;
     - bottom left: a panel seen from behind, twosided around bumpmap around an anisotropic ggx
       roughconductor;
     - bottom right: a panel seen from behind, bumpmap around twosided diffuse, without the
       shadowing function. -->
<scene version="3.0.0">
    <default name="scale" value="0.2"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4.2" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
    <emitter type="point">
        <point name="position" x="-3" y="2.2" z="1.2"/>
        <rgb name="intensity" value="14"/>
    </emitter>
    <emitter type="point">
        <point name="position" x="2.8" y="-2.4" z="1.6"/>
        <rgb name="intensity" value="6"/>
    </emitter>
    <texture type="bitmap" id="ridges">
        <string name="filename" value="textures/ridges.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.65" y="0.65"/><translate x="-0.72" y="0.72"/></transform>
        <bsdf type="bumpmap">
            <ref id="ridges"/>
            <float name="scale" value="$scale"/>
            <bsdf type="roughplastic">
                <rgb name="diffuse_reflectance" value="0.7, 0.6, 0.4"/>
                <float name="alpha" value="0.12"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.62"/>
        <transform name="to_world"><rotate x="1" angle="-70"/><translate x="0.72" y="0.72"/></transform>
        <bsdf type="bumpmap">
            <texture type="bitmap" name="height">
                <string name="filename" value="textures/ridges.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv"><scale x="3" y="2"/></transform>
            </texture>
            <float name="scale" value="$scale"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="160"/><scale x="0.65" y="0.65"/><translate x="-0.72" y="-0.72"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="bumpmap">
                <ref id="ridges"/>
                <float name="scale" value="$scale"/>
                <bsdf type="roughconductor">
                    <string name="material" value="Au"/>
                    <string name="distribution" value="ggx"/>
                    <float name="alpha_u" value="0.3"/>
                    <float name="alpha_v" value="0.08"/>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="160"/><scale x="0.65" y="0.65"/><translate x="0.72" y="-0.72"/>
        </transform>
        <bsdf type="bumpmap">
            <ref id="ridges"/>
            <float name="scale" value="$scale"/>
            <boolean name="use_shadowing_function" value="false"/>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.4"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
</scene>
