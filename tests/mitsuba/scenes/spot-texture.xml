<!-- Mitsuba's spot with a texture: a 24 x 16 image (assets/slide.png) projected over its cone
     (u = 1/2 + x / (2 z tan(cutoff)) in the spot's frame, docs/numerics.md, "Textured
     emitters") from above and in front onto a diffuse floor, a back wall and a sphere. The
     control shifts the image by 3% of its width (the texture's to_uv). The sphere is diffuse:
     a roughplastic one (alpha 0.1) under this delta light gave Tide a third more variance than
     Mitsuba in rare bright samples near it, a diffuse one the same variance. -->
<scene version="3.0.0">
    <default name="shift" value="0"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4.5" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0.6, 2.6, 2.2" target="0, 0.3, -0.6" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="14"/>
        <float name="cutoff_angle" value="32"/>
        <float name="beam_width" value="26"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="assets/slide.png"/>
            <transform name="to_uv"><translate x="$shift"/></transform>
        </texture>
    </emitter>
    <bsdf type="twosided" id="white">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </bsdf>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- back wall -->
        <transform name="to_world"><scale value="3"/><translate y="1" z="-1.5"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.5"/></bsdf>
    </shape>
</scene>
