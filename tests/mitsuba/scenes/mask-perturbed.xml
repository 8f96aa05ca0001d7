<!-- Mitsuba's mask around a normalmap and around a bumpmap (docs/brdfs.md, "Null and mask"): a
     crossing goes straight on (wi = -wo, weight 1, whatever the perturbed frame), otherwise the
     perturbed BSDF scatters, weighted by the opacity. In front of a checkered wall, under a
     grazing point light, a small area light and a dim sky:
     - top left: a panel turned 62 degrees from the view, mask $op (default 0.35) around
       normalmap (textures/domes.png) around a one-sided diffuse;
     - right: a sphere, mask 0.4 around bumpmap (textures/ridges.png, repeated 3 x 2, scale 0.2)
       around a one-sided roughplastic (its crossings see the inside of its back: black but
       crossed);
     - bottom left: a panel seen from behind, mask 0.35 around twosided around a steep bumpmap
       (scale 1.5) around an anisotropic ggx roughconductor: weighting its crossings with the
       map's shadowing function, as the map's own directions are, darkens the wall seen
       through it by 15 to 30% (the case then passes 92.94%).
     Control: the top panel's opacity 0.35 -> 0.5. -->
<scene version="3.0.0">
    <default name="op" value="0.35"/>
    <integrator type="path"><integer name="max_depth" value="5"/></integrator>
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
    <shape type="rectangle">  <!-- a small area light above the right, facing down -->
        <transform name="to_world">
            <scale x="0.4" y="0.3"/><rotate x="1" angle="90"/><translate x="0.8" y="1.7" z="0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <texture type="bitmap" id="domes">
        <string name="filename" value="textures/domes.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <texture type="bitmap" id="ridges">
        <string name="filename" value="textures/ridges.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <shape type="rectangle">  <!-- the wall behind -->
        <transform name="to_world"><scale value="1.8"/><translate z="-1.2"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.15, 0.25, 0.55"/>
                <rgb name="color1" value="0.85, 0.8, 0.65"/>
                <transform name="to_uv"><scale x="5" y="5"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.85" y="0.6"/><rotate y="1" angle="-62"/><translate x="-0.8" y="0.55" z="0.4"/>
        </transform>
        <bsdf type="mask">
            <float name="opacity" value="$op"/>
            <bsdf type="normalmap">
                <ref name="normalmap" id="domes"/>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.7, 0.6"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world"><rotate x="1" angle="-70"/><translate x="0.7" y="0.1" z="0.3"/></transform>
        <bsdf type="mask">
            <float name="opacity" value="0.4"/>
            <bsdf type="bumpmap">
                <texture type="bitmap" name="height">
                    <string name="filename" value="textures/ridges.png"/>
                    <boolean name="raw" value="true"/>
                    <transform name="to_uv"><scale x="3" y="2"/></transform>
                </texture>
                <float name="scale" value="0.2"/>
                <bsdf type="roughplastic">
                    <rgb name="diffuse_reflectance" value="0.8, 0.35, 0.2"/>
                    <float name="alpha" value="0.12"/>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="140"/><scale x="0.6" y="0.55"/><translate x="-0.6" y="-0.75" z="0.5"/>
        </transform>
        <bsdf type="mask">
            <float name="opacity" value="0.35"/>
            <bsdf type="twosided">
                <bsdf type="bumpmap">
                    <ref id="ridges"/>
                    <float name="scale" value="1.5"/>
                    <bsdf type="roughconductor">
                        <string name="material" value="Au"/>
                        <string name="distribution" value="ggx"/>
                        <float name="alpha_u" value="0.3"/>
                        <float name="alpha_v" value="0.08"/>
                    </bsdf>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
</scene>
