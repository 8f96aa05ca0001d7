<!-- Instances that only a two-level BVH renders as Mitsuba does: a group of a textured
     sphere, a PLY mesh with its own vertex normals and one whose normals Mitsuba computes
     (in the group's space), placed by non-uniform scales (the sphere becomes an ellipsoid,
     the normals go through the inverse transpose), a mirror and a rotation after a scale.
     The left instance is $sx wide (the control: 6% wider). -->
<scene version="3.0.0">
    <default name="sx" value="1.6"/>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 2.4, 5.5" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.4"/></emitter>
    <emitter type="point">
        <point name="position" x="3" y="5" z="4"/>
        <rgb name="intensity" value="25"/>
    </emitter>
    <shape type="rectangle">  <!-- the floor -->
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="shapegroup" id="piece">
        <shape type="sphere">
            <point name="center" x="0" y="0.5" z="0"/>
            <float name="radius" value="0.5"/>
            <bsdf type="plastic">
                <texture type="checkerboard" name="diffuse_reflectance">
                    <rgb name="color0" value="0.1, 0.3, 0.8"/>
                    <rgb name="color1" value="0.9, 0.8, 0.3"/>
                    <transform name="to_uv"><scale x="4" y="4"/></transform>
                </texture>
            </bsdf>
        </shape>
        <shape type="ply">
            <string name="filename" value="assets/mesh.ply"/>
            <transform name="to_world"><scale value="0.3"/><translate x="0.75" y="0.3"/></transform>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.15"/>
            </bsdf>
        </shape>
        <shape type="ply">
            <string name="filename" value="assets/ico-flat.ply"/>
            <transform name="to_world"><scale value="0.25"/><translate x="-0.7" y="0.25" z="0.3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
        </shape>
    </shape>
    <shape type="instance">  <!-- wide and flat: an ellipsoid -->
        <ref id="piece"/>
        <transform name="to_world"><scale x="$sx" y="0.6" z="1"/><translate x="-1.6" z="-0.6"/></transform>
    </shape>
    <shape type="instance">  <!-- mirrored in x, turned -->
        <ref id="piece"/>
        <transform name="to_world"><scale x="-1" y="1" z="1"/><rotate y="1" angle="30"/><translate x="1.3" z="0.2"/></transform>
    </shape>
    <shape type="instance">  <!-- tall, then turned about z: a sheared look -->
        <ref id="piece"/>
        <transform name="to_world"><scale x="0.7" y="1.4" z="0.7"/><rotate z="1" angle="20"/><translate x="0.1" y="0.2" z="1.3"/></transform>
    </shape>
</scene>
