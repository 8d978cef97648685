#define N 4
#define F(x) x
#if defined(TAPS) && TAPS > 2 || (N << 1) == 8
uniform vec2 Kernel[N], Other;
#elif F(1)
uniform float Maybe = 1.0;
#else
uniform Block { vec4 m; } block;
#endif
#undef N
#ifndef N
layout(location = 3) uniform highp float Last[TAPS * 2 - 1];
#endif
/* uniform float Hidden; */
void main() { float x = Last[0] + Other.x; }
