<!-- Sides: Mitsuba's opaque BSDFs reflect on the front of the surface (its winding normal)
     only, unless wrapped in twosided. Two panels turned away from the camera: the left one a
     bare diffuse ($left: black from behind), the right one twosided (lit from behind); below
     them a flipped sphere of bare rough conductor (its outside is its back: black) and an
     upright one wrapped in twosided. A floor, a ceiling light and a dim constant sky. The
     control shows the left panel's back (left=both). -->
<scene version="3.0.0">
    <default name="left" value="bare"/>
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
    <bsdf type="diffuse" id="bare"><rgb name="reflectance" value="0.8, 0.6, 0.3"/></bsdf>
    <bsdf type="twosided" id="both">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.6, 0.3"/></bsdf>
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
    <shape type="rectangle">  <!-- left panel, turned away from the camera -->
        <transform name="to_world">
            <scale x="0.55" y="0.5"/><rotate y="1" angle="160"/><translate x="-0.7" y="0.45"/>
        </transform>
        <ref id="$left"/>
    </shape>
    <shape type="rectangle">  <!-- right panel, turned away, twosided -->
        <transform name="to_world">
            <scale x="0.55" y="0.5"/><rotate y="1" angle="200"/><translate x="0.7" y="0.45"/>
        </transform>
        <ref id="both"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.6" z="0.3"/>
        <float name="radius" value="0.4"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="-0.6" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="twosided">
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
