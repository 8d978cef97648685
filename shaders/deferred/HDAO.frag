// HDAO: high-definition ambient occlusion (reference §4.6), written from the formulas. A pixel is occluded
// where it lies in a "valley": pairs of texels mirrored about it are both nearer to the eye than it by more
// than the accept radius and less than the reject radius. Pixels whose neighbourhood has agreeing normals
// (flat surfaces) are skipped first.
//
// Sampling: each ring-pattern offset o names a 2x2 block of GBuffer texels around centre + KernelScale * o
// (the original's gather), and each texel t of the block is paired with its exact point mirror 2c - t
// (what the original's mirrored gather with swizzled components pairs when KernelScale is 1). The weight
// of a texel is 1 / |o + d| (d its corner in the block), the inverse distance of its pattern position: for
// the first ring this is the original's weight table (total 5.30864); further out our weights follow the
// same formula rather than the original's fixed table. The occlusion is normalized by the sum of the
// weights of the gathers actually taken, so any gather count is normalized correctly.
//
// Variants: NORMALS (a second valley test on depths moved along the normals by NormalScale); BLUR (as in
// HBAO.frag).
#include "deferred/ao.glsl"

uniform sampler2D uRT1;
uniform vec2 uTargetSize;
uniform vec2 uKernelScale; // GBuffer size / (1024, 768), at least 1 (see AoPasses.cpp)
uniform int uGathers;      // 1..20 ring-pattern entries, ring by ring from the inside
uniform float uRejectRadius;
uniform float uAcceptRadius;
uniform float uNormalScale;
uniform float uAcceptAngle;
uniform float uContrast;

out vec4 fragColor;

const ivec2 kNormalPattern[4] = ivec2[4](ivec2(1, 8), ivec2(8, -1), ivec2(5, 4), ivec2(4, -4));

// Rings 1..4 with 2, 4, 6 and 8 entries.
const ivec2 kRingPattern[20] =
    ivec2[20](ivec2(1, -1), ivec2(0, 1), ivec2(0, 3), ivec2(2, 1), ivec2(3, -1), ivec2(1, -3), ivec2(1, -5),
              ivec2(3, -3), ivec2(5, -1), ivec2(4, 1), ivec2(2, 3), ivec2(0, 5), ivec2(0, 7), ivec2(2, 5),
              ivec2(4, 3), ivec2(6, 1), ivec2(7, -1), ivec2(5, -3), ivec2(3, -5), ivec2(1, -7));

const ivec2 kBlockCorner[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));

// The GBuffer's size (textureSize of uRT1) is an argument of every function that needs it, as in HBAO.frag:
// a global assigned in ambientOcclusion() and read in the functions above it is reported used uninitialized.

vec3 normalAt(ivec2 t, ivec2 size) {
    return gbuffer_decodeNormal(texelFetch(uRT1, clamp(t, ivec2(0), size - 1), 0).rg);
}

// 0.5 + a quarter of the summed disagreement of four mirrored normal pairs: 0.5 on flat surfaces.
float normalDisagreement(ivec2 c, ivec2 size) {
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        float d = dot(normalAt(c + kNormalPattern[i], size), normalAt(c - kNormalPattern[i] - ivec2(1), size));
        sum += d > uAcceptAngle ? 0.0 : 1.0 - abs(d) * 0.25;
    }
    return 0.5 + sum * 0.25;
}

// Depth of texel t for the valley tests (moved along its normal by NormalScale for the second one); ok is
// false off screen and on the background, which never occlude.
void depthsAt(ivec2 t, ivec2 size, out float z, out float zMoved, out bool ok) {
    ok = ao_onScreen(t, size);
    vec4 g = ok ? texelFetch(uRT1, t, 0) : vec4(0.0);
    ok = ok && ao_surface(g.b);
    z = g.b;
    zMoved = z;
#ifdef NORMALS
    // Along the normal, towards the side it faces: a normal facing the eye (+z in our view space) brings
    // the point nearer, i.e. lowers the linear depth.
    zMoved = z - gbuffer_decodeNormal(g.rg).z * uNormalScale;
#endif
}

float valley(float centre, float a, float b) {
    float da = centre - a;
    float db = centre - b;
    return (da < uRejectRadius && da > uAcceptRadius && db < uRejectRadius && db > uAcceptRadius) ? 1.0 : 0.0;
}

float ambientOcclusion() {
    ivec2 size = textureSize(uRT1, 0);
#ifdef BLUR
    ivec2 c = ao_centreTexel(gl_FragCoord.xy, uTargetSize, size);
#else
    ivec2 c = ivec2(gl_FragCoord.xy);
#endif
    float zc, zcMoved;
    bool okc;
    depthsAt(c, size, zc, zcMoved, okc);
    if (!okc) {
        return 1.0; // background
    }
    float disagreement = normalDisagreement(c, size);
    if (disagreement <= 0.5) {
        return 1.0; // flat neighbourhood: no valley to find
    }
    float occlusion = 0.0;
    float weights = 0.0;
    vec2 centre = vec2(c) + 0.5;
    for (int i = 0; i < uGathers; ++i) {
        ivec2 block = ivec2(floor(centre + uKernelScale * vec2(kRingPattern[i]) - 0.5));
        for (int k = 0; k < 4; ++k) {
            ivec2 t = block + kBlockCorner[k];
            float w = 1.0 / length(vec2(kRingPattern[i] + kBlockCorner[k]));
            weights += w;
            float za, zaMoved, zb, zbMoved;
            bool oka, okb;
            depthsAt(t, size, za, zaMoved, oka);
            depthsAt(2 * c - t, size, zb, zbMoved, okb);
            if (oka && okb) {
                float v = valley(zc, za, zb);
#ifdef NORMALS
                v += valley(zcMoved, zaMoved, zbMoved);
#endif
                occlusion += w * v * disagreement;
            }
        }
    }
#ifdef NORMALS
    const float kTests = 3.0; // the original's normalization: 3 with the normal test, 2 without
#else
    const float kTests = 2.0;
#endif
    float total = occlusion / (kTests * max(weights, 1.0e-6));
    return 1.0 - clamp(total * uContrast, 0.0, 1.0);
}

void main() {
    float ao = ao_saturate(ambientOcclusion());
#ifdef BLUR
    fragColor = vec4(ao, 0.0, 0.0, 1.0);
#else
    fragColor = vec4(0.0, 0.0, 0.0, ao); // RT0 with colour mask alpha only
#endif
}
