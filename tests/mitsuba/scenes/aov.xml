<!-- Mitsuba's aov integrator: every layer type Tide writes (the first hit's depth, position,
     geometric and shading normal, uv, albedo, shape and primitive index) beside the image of a
     nested path integrator named "img" (its layer img.R, G, B, A), through the default
     Gaussian pixel filter. A floor (a rectangle: two triangles), a PLY icosphere with computed
     vertex normals (320 triangles) in rough copper (its albedo is the BSDF towards the
     normal), a plastic sphere of radius $r (the control makes it 3% larger) and a smooth
     conductor cube (albedo 0), under a constant sky (alpha 1). Each shape has its own inline
     BSDF: Mitsuba numbers shapes in the order it creates them (docs/numerics.md, "The aov
     integrator"), which is the file's order for shapes nested alike. -->
<scene version="3.0.0">
    <default name="r" value="0.5"/>
    <integrator type="aov">
        <string name="aovs" value="dd:depth,pos:position,gn:geo_normal,sn:sh_normal,uv:uv,alb:albedo,si:shape_index,pi:prim_index"/>
        <integrator type="path" name="img">
            <integer name="max_depth" value="3"/>
        </integrator>
    </integrator>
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
            <scale value="2.5"/>
            <rotate x="1" angle="-90"/>
            <rotate y="1" angle="20"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.45, 0.4"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/ico-flat.ply"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="-0.8" y="0.05"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.75" y="-0.1" z="0.3"/>
        <float name="radius" value="$r"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.2, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate y="1" angle="30"/>
            <translate x="0.1" y="-0.25" z="-1.2"/>
        </transform>
        <bsdf type="conductor"/>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.8, 0.9, 1.0"/>
    </emitter>
</scene>
