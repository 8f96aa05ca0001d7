<!-- Mitsuba's blendbsdf: four spheres on a grey floor under an area light and a dim sky. From
     left to right: a blue diffuse and a rough gold blended with a constant weight ($w, default 0.5),
     a twosided diffuse and a rough copper blended by a checkerboard weight (0.9 and $c1, default 0.15), a
     smooth glass and a smooth copper blended 0.4 (delta lobes only), and a nested blend: a
     bitmap-weighted blend of a rough plastic and a rough aluminium (tiles.png: Mitsuba takes its
     luminance), blended 0.6 with a blue diffuse. No blend mixes a delta lobe with a smooth one,
     which Tide refuses (docs/brdfs.md, "blendbsdf"). Control: the constant weight 0.5 -> 0.45. -->
<scene version="3.0.0">
    <default name="w" value="0.5"/>
    <default name="c1" value="0.15"/>
    <path value="../../../scenes/textures"/>
    <integrator type="path"><integer name="max_depth" value="6"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 4.6" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
        </film>
    </sensor>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.45"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale x="1.2" y="0.6"/><rotate x="1" angle="90"/><translate y="2.2" z="0.6"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>
    <shape type="sphere">
        <point name="center" x="-1.5" y="0" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="$w"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.05, 0.1, 0.4"/></bsdf>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <string name="distribution" value="ggx"/>
                <float name="alpha" value="0.3"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <texture type="checkerboard" name="weight">
                <float name="color0" value="0.9"/>
                <float name="color1" value="$c1"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
            </bsdf>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <string name="distribution" value="ggx"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.4"/>
            <bsdf type="dielectric"/>
            <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="0" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.6"/>
            <bsdf type="blendbsdf">
                <texture type="bitmap" name="weight">
                    <string name="filename" value="tiles.png"/>
                </texture>
                <bsdf type="roughplastic">
                    <rgb name="diffuse_reflectance" value="0.7, 0.1, 0.1"/>
                    <float name="alpha" value="0.3"/>
                    <string name="distribution" value="ggx"/>
                </bsdf>
                <bsdf type="roughconductor">
                    <string name="material" value="Al"/>
                    <string name="distribution" value="ggx"/>
                    <float name="alpha" value="0.15"/>
                </bsdf>
            </bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.8"/></bsdf>
        </bsdf>
    </shape>
</scene>
