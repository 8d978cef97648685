// Further levels of the log-average reduction: the count-weighted mean of the existing 2x2 children, so odd
// sizes lose nothing and every pixel has the same weight in the end.
uniform sampler2D uLevel;

out vec4 fragColor;

void main() {
    ivec2 size = textureSize(uLevel, 0);
    ivec2 base = ivec2(gl_FragCoord.xy) * 2;
    float weighted = 0.0;
    float count = 0.0;
    float nonFinite = 0.0;
    float background = 0.0;
    for (int k = 0; k < 4; ++k) {
        ivec2 p = base + ivec2(k & 1, k >> 1);
        if (p.x >= size.x || p.y >= size.y) {
            continue;
        }
        vec4 t = texelFetch(uLevel, p, 0);
        weighted += t.g * t.r;
        count += t.g;
        nonFinite += t.b;
        background += t.a;
    }
    fragColor = vec4(count > 0.0 ? weighted / count : 0.0, count, nonFinite, background);
}
