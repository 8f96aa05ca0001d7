<!-- Anisotropic roughness outside normal and bump maps: the BRDF's axes follow dp/du, as
     Mitsuba's shading frame does (a sphere's along its meridians and parallels, a turned
     rectangle's along its edges, a PLY mesh's along its uv). GGX and Beckmann roughconductors,
     a principled with anisotropic 0.9 and a rough glass slab. The left sphere's alpha_u is $au
     and its alpha_v $av (the control swaps them: the same roughness, the axes turned 90
     degrees). -->
<scene version="3.0.0">
    <default name="au" value="0.03"/>
    <default name="av" value="0.35"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 5" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
    <emitter type="point">
        <point name="position" x="1.5" y="4" z="3"/>
        <rgb name="intensity" value="30"/>
    </emitter>
    <shape type="rectangle">  <!-- the floor, turned 30 degrees about y -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><rotate y="1" angle="30"/></transform>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.4"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <transform name="to_world"><rotate x="1" angle="50"/></transform>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="$au"/>
            <float name="alpha_v" value="$av"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.3" y="0.5" z="0.3"/>
        <float name="radius" value="0.5"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.8, 0.3, 0.2"/>
            <float name="metallic" value="0.8"/>
            <float name="roughness" value="0.4"/>
            <float name="anisotropic" value="0.9"/>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="assets/mesh.ply"/>
        <transform name="to_world"><scale value="0.45"/><rotate z="1" angle="35"/><translate x="1.35" y="0.5" z="-0.2"/></transform>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <string name="distribution" value="beckmann"/>
            <float name="alpha_u" value="0.4"/>
            <float name="alpha_v" value="0.04"/>
        </bsdf>
    </shape>
    <shape type="cube">  <!-- a slab of rough glass in front -->
        <transform name="to_world"><scale x="0.4" y="0.25" z="0.05"/><rotate y="1" angle="20"/><translate x="-0.2" y="0.25" z="1.4"/></transform>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.02"/>
            <float name="alpha_v" value="0.3"/>
        </bsdf>
    </shape>
</scene>
