<!-- Textured area emitters: a rectangle whose radiance is a checkerboard (4 x 4 squares, the
     control darkens its colour0 by 5%), tilted towards the camera and the floor, a bent mesh
     strip with another checkerboard (assets/strip.ply: its uvs stretch unevenly over its area)
     and a rotated sphere whose radiance is a bitmap (textures/glow.png), seen directly and
     lighting a diffuse floor and back wall. Mitsuba samples such emitters in their uv space (uniformly
     for a checkerboard, by the bitmap's texels), Tide by area or solid angle with the texture
     at the point's uv (docs/numerics.md, "Textured emitters"). -->
<scene version="3.0.0">
    <default name="c0" value="1.0, 0.85, 0.5"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 3.6" target="0, 0.45, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.7"/></bsdf>
    <shape type="rectangle">  <!-- floor -->
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- back wall -->
        <transform name="to_world"><scale value="2.5"/><translate y="1" z="-1.2"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">  <!-- the checkerboard light -->
        <transform name="to_world">
            <scale x="0.45" y="0.35"/>
            <rotate x="1" angle="35"/>
            <translate x="-0.55" y="1.0" z="-0.4"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="$c0"/>
                <rgb name="color1" value="0.1, 0.3, 1.0"/>
                <transform name="to_uv"><scale value="2"/></transform>
            </texture>
        </emitter>
    </shape>
    <shape type="ply">  <!-- a mesh light: its uv density varies over its area -->
        <string name="filename" value="assets/strip.ply"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world">
            <rotate x="1" angle="25"/>
            <translate x="0.5" y="1.12" z="-0.9"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="0.9, 0.45, 0.8"/>
                <rgb name="color1" value="0.3, 0.9, 0.4"/>
                <transform name="to_uv"><scale x="3" y="1"/></transform>
            </texture>
        </emitter>
    </shape>
    <shape type="sphere">  <!-- the bitmap light -->
        <float name="radius" value="0.35"/>
        <transform name="to_world">
            <rotate x="1" angle="70"/>
            <rotate y="1" angle="-30"/>
            <translate x="0.6" y="0.45"/>
        </transform>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="textures/glow.png"/>
            </texture>
        </emitter>
    </shape>
</scene>
