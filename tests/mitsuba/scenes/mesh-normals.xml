<!-- A PLY mesh without normals, as Mitsuba shades it: its vertex normals are computed from the
     faces (angle-weighted), so the 320-face icosphere looks round, and the same mesh scaled
     flat into an ellipsoid (the normals follow the placed mesh). $face_normals true (the
     control) shades the faces flat. -->
<scene version="3.0.0">
    <default name="face_normals" value="false"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, 0.2, 0" up="0, 1, 0"/>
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
    <shape type="ply">
        <string name="filename" value="assets/ico-flat.ply"/>
        <boolean name="face_normals" value="$face_normals"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="-0.75" y="0.1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/ico-flat.ply"/>
        <boolean name="face_normals" value="$face_normals"/>
        <transform name="to_world">
            <scale x="0.7" y="0.4" z="0.5"/>
            <rotate y="1" angle="30"/>
            <translate x="0.8" y="-0.15"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.2"/></bsdf>
    </shape>
    <emitter type="point">
        <point name="position" x="2" y="4" z="3"/>
        <rgb name="intensity" value="15, 15, 15"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.55, 0.6"/>
    </emitter>
</scene>
