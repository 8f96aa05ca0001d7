<!-- shapegroup and instance: a group of a checkered cube, a gold sphere and a PLY mesh, placed
     three times by the instances' to_world (turned, scaled, moved) on a floor under a constant
     sky and a point light. The right instance turns $angle degrees about y (the control turns
     it 5 more). -->
<scene version="3.0.0">
    <default name="angle" value="40"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 5" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
    <emitter type="point">
        <point name="position" x="2" y="4" z="3"/>
        <rgb name="intensity" value="20"/>
    </emitter>
    <shape type="rectangle">  <!-- the floor -->
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="shapegroup" id="piece">
        <shape type="cube">
            <transform name="to_world"><scale value="0.35"/><translate y="0.35"/></transform>
            <bsdf type="diffuse">
                <texture type="checkerboard" name="reflectance">
                    <rgb name="color0" value="0.8, 0.2, 0.1"/>
                    <rgb name="color1" value="0.9, 0.9, 0.8"/>
                    <transform name="to_uv"><scale x="3" y="3"/></transform>
                </texture>
            </bsdf>
        </shape>
        <shape type="sphere">
            <point name="center" x="0" y="0.95" z="0"/>
            <float name="radius" value="0.25"/>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </shape>
        <shape type="ply">
            <string name="filename" value="assets/mesh.ply"/>
            <transform name="to_world"><scale value="0.25"/><translate x="0.6" y="0.25"/></transform>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf></bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="piece"/>
        <transform name="to_world"><rotate y="1" angle="-30"/><translate x="-1.5" z="-0.5"/></transform>
    </shape>
    <shape type="instance">
        <ref id="piece"/>
        <transform name="to_world"><scale value="0.7"/><translate z="0.6"/></transform>
    </shape>
    <shape type="instance">
        <ref id="piece"/>
        <transform name="to_world"><rotate y="1" angle="$angle"/><translate x="1.4" z="-0.3"/></transform>
    </shape>
</scene>
