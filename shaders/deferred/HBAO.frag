// HBAO: horizon-based ambient occlusion (reference §4.5), written from the formulas. For each of
// uNumDirections screen directions (rotated per pixel by the random texture) it marches up to uNumSteps
// texels within the projected radius and accumulates how far the horizon rises above the tangent plane
// (raised by the angle bias), weighted by the distance falloff.
//
// Frame: the formulas are written for a view space with +z forward; ours looks down -z. Every position and
// normal is mirrored into that frame once, E = (P.xy, z) with z = RT1.b > 0 and N = (n.xy, -n.z); nothing
// else changes. Marching is in whole GBuffer texels (the original snapped uv offsets to texel centres), so
// the tangent uses per-texel differences without the original's H/W factor, which only converted uv units.
//
// Variants: NORMALS (tangent plane from the GBuffer normal, else from raw neighbour positions); BLUR (the
// result goes to the reduced AO target for the bilateral blur, else straight into RT0.a at full size).
#include "deferred/ao.glsl"

uniform sampler2D uRT1;
uniform sampler2D uRandom; // 64x64 (cos a, sin a, jitter, 0), nearest, repeat
uniform vec2 uTargetSize;  // the target this draw renders
uniform vec2 uRandomUVScale;
uniform float uRadius;      // SceneScale * AORadius, scene units
uniform float uRadius2;     // its square
uniform float uAttenuation; // falloff 1 - Attenuation * (d / R)^2
uniform float uAngleBias;   // radians, [0, 89 degrees]
uniform float uContrast;    // Contrast / (1 - sin(AngleBias))
uniform int uNumSteps;
uniform int uNumDirections;

out vec4 fragColor;

const float kHalfPi = 1.57079632679;
const float kTwoPi = 6.28318530718;

// Every function that needs the GBuffer's size takes it as an argument (size, from textureSize of uRT1): a
// global assigned in ambientOcclusion() and read in functions above it is what the compiler has to report
// as used uninitialized, since it cannot see that every call comes after the assignment.

// The eye position (+z forward) of texel t at linear depth z.
vec3 eyePosition(ivec2 t, float z, ivec2 size) {
    vec3 p = gbuffer_viewPosition((vec2(t) + 0.5) / vec2(size), z);
    return vec3(p.xy, z);
}

// Elevation of a direction above the plane facing the eye: asin(-T.z / |T|), 0 for a null or unusable T
// (where the original's atan(-T.z / |T.xy|) divides by zero).
float elevation(vec3 t) {
    float l = length(t);
    return l > 0.0 && l < 1.0e30 ? asin(clamp(-t.z / l, -1.0, 1.0)) : 0.0;
}

// Neighbour positions for the tangent basis: `ok` is false off screen and on the background.
#ifdef NORMALS
// Where the tangent plane dot(N, X) = w meets the view ray through texel t; at silhouettes (the plane seen
// edge-on or from behind) the texel's own position, as in the original. The ray is X(z) = A z + B, which
// covers orthographic cameras too.
vec3 neighbour(ivec2 t, ivec2 size, vec3 n, float w, out bool ok) {
    ok = ao_onScreen(t, size);
    if (!ok) {
        return vec3(0.0);
    }
    vec2 ndc = (vec2(t) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec3 a = vec3(ndc * ppfx_RayScale, 1.0);
    vec3 b = vec3(ndc * ppfx_RayOffset, 0.0);
    float na = dot(n, a);
    if (na < -1.0e-4 * length(a)) {
        float z = (w - dot(n, b)) / na;
        if (z > 0.0 && z < 1.0e30) {
            return a * z + b;
        }
    }
    float zt = texelFetch(uRT1, t, 0).b;
    ok = ao_surface(zt);
    return eyePosition(t, zt, size);
}
#else
vec3 neighbour(ivec2 t, ivec2 size, out bool ok) {
    ok = ao_onScreen(t, size);
    float zt = ok ? texelFetch(uRT1, t, 0).b : 0.0;
    ok = ok && ao_surface(zt);
    return eyePosition(t, zt, size);
}
#endif

// The shorter of the forward and backward differences (so an edge on one side does not bend the plane);
// an unusable side loses, and with both unusable the difference is 0 (elevation() then returns 0).
vec3 shorterDifference(vec3 p, vec3 forward, bool forwardOk, vec3 backward, bool backwardOk) {
    vec3 f = forward - p;
    vec3 b = p - backward;
    if (!forwardOk) {
        return backwardOk ? b : vec3(0.0);
    }
    if (!backwardOk) {
        return f;
    }
    return dot(f, f) < dot(b, b) ? f : b;
}

// Occlusion along one direction: delta is the step in whole texels, start the jittered first offset.
float horizonOcclusion(ivec2 c, ivec2 size, vec3 p, vec2 start, vec2 delta, int steps, vec3 dPdu,
                       vec3 dPdv) {
    if (delta == vec2(0.0)) {
        return 0.0; // the step rounds to no texel: nothing to march over
    }
    float sinH = sin(min(elevation(delta.x * dPdu + delta.y * dPdv) + uAngleBias, kHalfPi));
    float ao = 0.0;
    vec2 at = vec2(c) + start;
    for (int j = 0; j < steps; ++j) {
        at += delta;
        ivec2 t = ivec2(at);
        if (!ao_onScreen(t, size)) {
            break; // nothing is known beyond the image
        }
        float zs = texelFetch(uRT1, t, 0).b;
        if (!ao_surface(zs)) {
            continue; // the background is infinitely far: it never occludes
        }
        vec3 d = eyePosition(t, zs, size) - p;
        float d2 = dot(d, d);
        if (d2 < uRadius2 && d2 > 0.0) {
            // sin of the sample's elevation, (P.z - S.z) / |S - P|: comparing sines is comparing the
            // original's tangents without its 1 / |S.xy - P.xy| and tan(pi/2) singularities.
            float sinS = -d.z * inversesqrt(d2);
            if (sinS > sinH) {
                ao += max(1.0 - uAttenuation * d2 / uRadius2, 0.0) * (sinS - sinH);
                sinH = sinS;
            }
        }
    }
    return ao;
}

float ambientOcclusion() {
    ivec2 size = textureSize(uRT1, 0);
#ifdef BLUR
    ivec2 c = ao_centreTexel(gl_FragCoord.xy, uTargetSize, size);
#else
    ivec2 c = ivec2(gl_FragCoord.xy);
#endif
    vec4 g = texelFetch(uRT1, c, 0);
    if (!ao_surface(g.b)) {
        return 1.0; // background: nothing to occlude
    }
    vec3 p = eyePosition(c, g.b, size);

    // The radius projected to texels: the view at depth z spans 2 * (RayScale z + RayOffset).
    vec2 halfView = max(ppfx_RayScale * g.b + ppfx_RayOffset, vec2(1.0e-30));
    vec2 radiusTexels = 0.5 * uRadius * vec2(size) / halfView;
    float n = min(float(uNumSteps), min(radiusTexels.x, radiusTexels.y));
    if (!(n >= 1.0)) {
        return 1.0; // the radius covers less than a texel (or is 0): no occlusion to find
    }
    vec2 stepTexels = radiusTexels / (n + 1.0);
    int steps = int(n);

    bool okR, okL, okT, okB;
#ifdef NORMALS
    vec3 nv = gbuffer_decodeNormal(g.rg);
    vec3 nrm = vec3(nv.xy, -nv.z);
    float w = dot(p, nrm);
    vec3 pr = neighbour(c + ivec2(1, 0), size, nrm, w, okR);
    vec3 pl = neighbour(c - ivec2(1, 0), size, nrm, w, okL);
    vec3 pt = neighbour(c + ivec2(0, 1), size, nrm, w, okT);
    vec3 pb = neighbour(c - ivec2(0, 1), size, nrm, w, okB);
#else
    vec3 pr = neighbour(c + ivec2(1, 0), size, okR);
    vec3 pl = neighbour(c - ivec2(1, 0), size, okL);
    vec3 pt = neighbour(c + ivec2(0, 1), size, okT);
    vec3 pb = neighbour(c - ivec2(0, 1), size, okB);
#endif
    vec3 dPdu = shorterDifference(p, pr, okR, pl, okL);
    vec3 dPdv = shorterDifference(p, pt, okT, pb, okB);

    vec3 rnd = texture(uRandom, gl_FragCoord.xy / uTargetSize * uRandomUVScale).xyz;
    float ao = 0.0;
    for (int d = 0; d < uNumDirections; ++d) {
        float angle = kTwoPi * float(d) / float(uNumDirections);
        vec2 dir = vec2(cos(angle), sin(angle));
        dir = vec2(dir.x * rnd.x - dir.y * rnd.y, dir.x * rnd.y + dir.y * rnd.x); // rotate by the random angle
        vec2 delta = dir * stepTexels;
        ao += horizonOcclusion(c, size, p, round(rnd.z * delta), round(delta), steps, dPdu, dPdv);
    }
    return 1.0 - ao / float(uNumDirections) * uContrast;
}

void main() {
    float ao = ao_saturate(ambientOcclusion());
#ifdef BLUR
    fragColor = vec4(ao, 0.0, 0.0, 1.0);
#else
    fragColor = vec4(0.0, 0.0, 0.0, ao); // RT0 with colour mask alpha only
#endif
}
