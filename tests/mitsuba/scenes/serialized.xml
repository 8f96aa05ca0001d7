<!-- Mitsuba's serialized meshes (assets/ico.serialized, made by assets/make_serialized.py):
     mesh 0 (the default), a tetrahedron, shaded with face normals (computed ones would bend
     54 degrees from its faces, where Tide's shading-normal rule is not Mitsuba's); mesh 1, an
     icosphere with normals and texture coordinates in double precision, checker-textured;
     mesh 2, a finer icosphere without either (Mitsuba computes its normals). The control
     shades the third with face normals. -->
<scene version="3.0.0">
    <default name="fn" value="false"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, 0.1, 0" up="0, 1, 0"/>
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
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.4, 0.4"/></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="assets/ico.serialized"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate y="1" angle="20"/>
            <translate x="-1.2" y="-0.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="assets/ico.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="0" y="0.05"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.1, 0.3, 0.8"/>
                <rgb name="color1" value="0.9, 0.9, 0.2"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="assets/ico.serialized"/>
        <integer name="shape_index" value="2"/>
        <boolean name="face_normals" value="$fn"/>
        <transform name="to_world">
            <scale value="0.5"/>
            <translate x="1.25" y="-0.05"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="2" y="4" z="3"/>
        <rgb name="intensity" value="15, 15, 15"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.55, 0.6"/>
    </emitter>
</scene>
