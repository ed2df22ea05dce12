// The frames pass's slivers, given in clip space with their depth: a sliver
// over part of a band is cut to the band's two rows by the near and far
// planes (frameSlivers.ts), so its z goes through.
precision highp float;

in vec3 position;

void main() {
  gl_Position = vec4(position, 1.0);
}
