// The fullscreen triangle of the deferred image-space passes (no vertex buffers). vUv is the normalized
// position in the target, (0,0) = lower-left; passes that read same-size targets use gl_FragCoord instead.
out vec2 vUv;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
