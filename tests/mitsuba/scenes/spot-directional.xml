<!-- Mitsuba's spot and directional emitters: a spot from above ($cutoff degrees, beam width 18:
     a bright disc with a linear rim on the floor, the control narrows it) and a warm
     directional light at a slant, over a diffuse floor with a sphere and a box. The two
     lights' powers are about equal: Tide picks lights by power (Mitsuba uniformly), and a
     directional light's power is that over the scene's bounding sphere, pi R^2 E; far apart,
     Tide's noise in the spot's disc would fail the per-pixel test though the means agree. -->
<scene version="3.0.0">
    <default name="cutoff" value="30"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 3, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.1" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="30"/>
            <translate x="1.2" y="-0.1" z="0.3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0.3, 3, 0.5" target="0.3, 0, 0.3" up="0, 0, 1"/>
        </transform>
        <rgb name="intensity" value="40, 40, 34"/>
        <float name="cutoff_angle" value="$cutoff"/>
        <float name="beam_width" value="18"/>
    </emitter>
    <emitter type="directional">
        <vector name="direction" x="1" y="-1" z="-0.5"/>
        <rgb name="irradiance" value="0.6, 0.45, 0.3"/>
    </emitter>
</scene>
