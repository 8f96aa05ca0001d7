<!-- Area emitters on low-poly meshes with vertex normals (docs/numerics.md, "Mesh normals"):
     Mitsuba's area emitter takes its side and cosine from the shading normal, both where a ray
     hits it and where next-event estimation samples a point on it (its mesh's sample_position
     returns the interpolated normal). A tetrahedron (assets/tetra.ply: Mitsuba's computed
     vertex normals, 70.5 degrees off its faces') and an icosahedron (assets/colour-ico.ply)
     emit, seen directly and lighting a floor, a wall and a diffuse sphere; no environment.
     $le: the tetrahedron's radiance. The control renders it with Tide's rule
     (--shading-normals tide: the faces' normals emit). -->
<scene version="3.0.0">
    <default name="le" value="4, 3.2, 2.2"/>
    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 1.0, 4.5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.75"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- wall, facing the camera -->
        <transform name="to_world"><scale value="4"/><translate z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/tetra.ply"/>
        <transform name="to_world">
            <scale value="0.7"/><rotate y="1" angle="25"/><rotate x="1" angle="-15"/><translate x="-0.8" y="0.1" z="0.1"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="$le"/></emitter>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/colour-ico.ply"/>
        <transform name="to_world"><scale value="0.35"/><translate x="0.2" y="0.75" z="-0.6"/></transform>
        <emitter type="area"><rgb name="radiance" value="1.5, 2, 3"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.85" y="-0.3" z="0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.4"/></bsdf>
    </shape>
</scene>
