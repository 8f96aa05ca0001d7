<!-- Low-poly meshes shaded with the normals Mitsuba computes for them (PLY files without
     normals, no face_normals): an icosahedron (20 faces, one-sided diffuse) and a tetrahedron
     (4 faces, its vertex normals 70.5 degrees off its faces', a plastic inside twosided) on a
     floor, lit by a low point light from the side and a dim sky, so that silhouettes (viewers
     below the shading horizon) and grazing light (directions below the faces but above the
     shading horizon) fill much of the image. The meshes: assets/make_colour_plys.py,
     assets/make_smooth_plys.py. $kd: the icosahedron's colour. -->
<scene version="3.0.0">
    <default name="kd" value="0.8, 0.65, 0.4"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.05, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/><translate y="-0.75"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/colour-ico.ply"/>
        <transform name="to_world"><scale value="0.75"/><rotate y="1" angle="15"/><translate x="-0.8"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="$kd"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/tetra.ply"/>
        <transform name="to_world">
            <scale value="0.9"/><rotate y="1" angle="20"/><rotate x="1" angle="-10"/><translate x="0.85" y="-0.2" z="0.2"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="plastic">
                <rgb name="diffuse_reflectance" value="0.3, 0.55, 0.75"/>
            </bsdf>
        </bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="3.5" y="0.4" z="1.5"/>
        <rgb name="intensity" value="14"/>
    </emitter>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
</scene>
