// The hair's layer laid over the head's (see FrameLayers): the strands were
// blended over transparent black with the usual alpha blending, so the
// hair's colour comes premultiplied by its coverage and its alpha is
// 1 − Π(1 − a) over the strands; hair + (1 − alpha) · head is then what
// blending the same strands over the head gives.
precision highp float;

uniform highp sampler2D uHead;
uniform highp sampler2D uHair;

layout(location = 0) out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 head = texelFetch(uHead, p, 0);
  vec4 hair = texelFetch(uHair, p, 0);
  fragColour = hair + (1.0 - hair.a) * head;
}
