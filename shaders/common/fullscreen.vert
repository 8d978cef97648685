// The built-in vertex shader of every post-process pass: one triangle covering the target (no vertex buffers).
// It hands the fragment shader three views of the same position (see docs/formats.md, "Shader contract"):
//   vTexCoord     normalized [0,1] coordinates, (0,0) = lower-left, for sampler2D inputs
//   vSourcePixel  pixel coordinates in SourceColor, for sampler2DRect inputs
//   vScenePixel   pixel coordinates in SceneColor
uniform vec2 ppfx_SourceSize;
uniform vec2 ppfx_SceneSize;

out vec2 vTexCoord;
out vec2 vSourcePixel;
out vec2 vScenePixel;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vTexCoord = p;
    vSourcePixel = p * ppfx_SourceSize;
    vScenePixel = p * ppfx_SceneSize;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
