import { DirectionalLight, Group, HemisphereLight } from 'three';

/**
 * A portrait setup: a warm key light high and to the front right, a cool
 * fill from the left, a faint rim from behind, and a soft sky/ground
 * ambient so that no side of the head goes black.
 */
export function createStudioLights(): Group {
  const lights = new Group();
  lights.name = 'studio lights';

  const key = new DirectionalLight('#fff4e8', 2.4);
  key.name = 'key';
  key.position.set(0.55, 0.75, 0.9);
  lights.add(key);

  const fill = new DirectionalLight('#dfe8ff', 0.7);
  fill.name = 'fill';
  fill.position.set(-0.9, 0.15, 0.5);
  lights.add(fill);

  const rim = new DirectionalLight('#ffffff', 0.6);
  rim.name = 'rim';
  rim.position.set(-0.2, 0.5, -1);
  lights.add(rim);

  const ambient = new HemisphereLight('#f3f0ea', '#4a4440', 0.55);
  ambient.name = 'ambient';
  lights.add(ambient);
  return lights;
}
