// The head: a plain skin-like surface that receives the hair's shadow.
precision highp float;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;

in vec3 position;
in vec3 normal;
in vec3 color;

out vec3 vWorld;
out vec3 vNormal;
out vec3 vAlbedo;

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vWorld = world.xyz;
  vNormal = mat3(modelMatrix) * normal;
  vAlbedo = color;
  gl_Position = projectionMatrix * viewMatrix * world;
}
