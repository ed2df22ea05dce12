// Copies an already encoded frame (the source of a scissored FXAA pass).
precision highp float;

uniform highp sampler2D uScene;

in vec2 vUv;
layout(location = 0) out vec4 fragColour;

void main() {
  fragColour = texture(uScene, vUv);
}
