<!-- The Cornell box plus an emitting triangle of zero area (collinear vertices, zero-area-light.obj): ignored with a warning that says so; the image is cornell-ref.xml's, bit for bit. -->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="65"/></integrator>
    <include filename="cornell-parts.xml"/>
    <shape type="obj">
        <string name="filename" value="zero-area-light.obj"/>
        <emitter type="area"><rgb name="radiance" value="1000, 1000, 1000"/></emitter>
    </shape>
</scene>
