// The GBuffer pass's vertex stage: view-space position, normal and tangent frame; the tangent-space eye
// vector for parallax mapping. uNormalScale -1 flips the tangent frame for the back faces of two-sided materials.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;

uniform mat4 uWorldView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix; // inverse transpose of the world-view's 3x3
uniform float uNormalScale; // 1, or -1 for the back faces of two-sided materials

out vec3 vViewPosition;
out vec3 vNormal;
out vec2 vUv;
out vec3 vTangent;
out vec3 vBitangent;

void main() {
    vec4 p = uWorldView * vec4(aPosition, 1.0);
    vViewPosition = p.xyz;
    vNormal = uNormalMatrix * aNormal * uNormalScale;
    vec3 t = mat3(uWorldView) * aTangent.xyz;
    // The back faces of two-sided materials flip the whole tangent frame, not only the normal (glTF: their
    // normals are reversed), so a normal map gives the negated front normal there.
    vTangent = t * uNormalScale;
    // glTF: bitangent = cross(normal, tangent) * w, in the mesh's handedness.
    vBitangent = cross(normalize(uNormalMatrix * aNormal), t) * aTangent.w * uNormalScale;
    vUv = aUv;
    gl_Position = uProjection * p;
}
