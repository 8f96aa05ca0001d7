<!-- Mitsuba's normalmap: the dome map textures/domes.png ($map; the control reads the map with
     its green channel inverted) under a grazing point light and a dim sky, on
     - top left: a panel, normalmap around a one-sided diffuse;
     - top right: a sphere, normalmap around an anisotropic ggx roughconductor (the perturbed
       frame's tangent follows dp/du), the map repeated 4 x 2;
     - bottom left: a panel seen from behind, twosided around normalmap around roughplastic;
     - bottom right: a panel seen from behind, normalmap around twosided diffuse, with
       flip_invalid_normals off. -->
<scene version="3.0.0">
    <default name="map" value="textures/domes.png"/>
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
    <texture type="bitmap" id="domes">
        <string name="filename" value="$map"/>
        <boolean name="raw" value="true"/>
    </texture>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.65" y="0.65"/><translate x="-0.72" y="0.72"/></transform>
        <bsdf type="normalmap">
            <ref name="normalmap" id="domes"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.7, 0.6"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.62"/>
        <transform name="to_world"><rotate x="1" angle="-70"/><translate x="0.72" y="0.72"/></transform>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="$map"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <string name="distribution" value="ggx"/>
                <float name="alpha_u" value="0.08"/>
                <float name="alpha_v" value="0.3"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="160"/><scale x="0.65" y="0.65"/><translate x="-0.72" y="-0.72"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="normalmap">
                <ref name="normalmap" id="domes"/>
                <bsdf type="roughplastic">
                    <rgb name="diffuse_reflectance" value="0.2, 0.4, 0.7"/>
                    <float name="alpha" value="0.15"/>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="160"/><scale x="0.65" y="0.65"/><translate x="0.72" y="-0.72"/>
        </transform>
        <bsdf type="normalmap">
            <ref name="normalmap" id="domes"/>
            <boolean name="flip_invalid_normals" value="false"/>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
</scene>
