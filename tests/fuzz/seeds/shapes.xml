<scene version="3.0.0">
    <default name="spp" value="4"/>
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 0, -4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="24"/></film>
    </sensor>
    <bsdf type="diffuse" id="grey"/>
    <shape type="obj">
        <string name="filename" value="mesh.obj"/>
        <boolean name="flip_tex_coords" value="false"/>
        <transform name="to_world"><scale x="2" y="1" z="-1"/><rotate z="1" angle="30"/></transform>
        <ref id="grey"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="mesh.ply"/>
        <boolean name="flip_normals" value="true"/>
        <boolean name="face_normals" value="false"/>
        <transform name="to_world"><matrix value="1 0 0 1  0 2 0 0  0 0 1 0  0 0 0 1"/></transform>
        <bsdf type="roughconductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="disk"><emitter type="area"><rgb name="radiance" value="1, 2, 3"/></emitter></shape>
    <shape type="cube"><boolean name="flip_normals" value="true"/></shape>
    <shape type="rectangle"><transform name="to_world"><translate z="1"/></transform></shape>
</scene>
