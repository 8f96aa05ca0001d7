<!-- The Cornell box (../cornell-box.xml at 64 x 64): the reference the scaled, moved and zero-area-emitter cases compare with. -->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="65"/></integrator>
    <include filename="cornell-parts.xml"/>

</scene>
