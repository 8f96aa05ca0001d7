<!-- Mitsuba's mesh_attribute: a wavy grid whose diffuse colour is its PLY vertex colours
     (ASCII floats, interpolated across each triangle) and an icosahedron whose diffuse colour is
     its face colours (binary big-endian doubles) times $s, flat shaded, on a floor
     under a light, a dim sky. The meshes are made by assets/make_colour_plys.py. The control reads the
     icosahedron's vertex colours instead of its face colours. -->
<scene version="3.0.0">
    <default name="s" value="0.9"/>
    <default name="ico" value="face_color"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4.5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world"><rotate x="1" angle="90"/><translate x="0.5" y="3" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/colour-grid.ply"/>
        <transform name="to_world">
            <rotate x="1" angle="-20"/><rotate y="1" angle="25"/><translate x="-0.9" y="0.1"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <texture type="mesh_attribute" name="reflectance">
                    <string name="name" value="vertex_color"/>
                </texture>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/colour-ico.ply"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world"><scale value="0.7"/><rotate y="1" angle="20"/><translate x="1" y="-0.2" z="0.3"/></transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="$ico"/>
                <float name="scale" value="$s"/>
            </texture>
        </bsdf>
    </shape>
</scene>
