// The nearest hair per light texel, for deep opacity maps: depth-tested
// ribbons written as their normalised light depth.
precision highp float;

in float vDepth;
in float vCoverage;

layout(location = 0) out vec4 nearest;

void main() {
  nearest = vec4(vDepth, 0.0, 0.0, 1.0);
}
