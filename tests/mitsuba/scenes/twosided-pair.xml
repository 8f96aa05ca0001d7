<!-- twosided with two BSDFs: the first on the front of the surface (its winding normal), the
     second behind it. Two panels with the same pair, the left one facing the camera (its
     front: a blue diffuse), the right one turned away (its back: an orange rough plastic); a
     sphere with a pair (outside: gold rough conductor, inside: diffuse) and one with
     flip_normals, whose outside is its back. A floor, a ceiling light and a dim constant sky.
     The control changes the back's diffuse colour ($back). -->
<scene version="3.0.0">
    <default name="back" value="0.8, 0.45, 0.2"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.6, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <bsdf type="twosided" id="pair">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="$back"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </bsdf>
    <shape type="rectangle">  <!-- floor, facing up -->
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">  <!-- the light, facing down -->
        <transform name="to_world">
            <scale value="0.6"/><rotate x="1" angle="90"/><translate y="2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">  <!-- left panel, towards the camera: its front -->
        <transform name="to_world">
            <scale x="0.55" y="0.5"/><rotate y="1" angle="20"/><translate x="-0.7" y="0.45"/>
        </transform>
        <ref id="pair"/>
    </shape>
    <shape type="rectangle">  <!-- right panel, turned away: its back -->
        <transform name="to_world">
            <scale x="0.55" y="0.5"/><rotate y="1" angle="200"/><translate x="0.7" y="0.45"/>
        </transform>
        <ref id="pair"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.6" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="twosided">
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.7, 0.3"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">  <!-- flipped: its outside is its back -->
        <point name="center" x="0.6" y="-0.6" z="0.3"/>
        <float name="radius" value="0.4"/>
        <boolean name="flip_normals" value="true"/>
        <ref id="pair"/>
    </shape>
</scene>
