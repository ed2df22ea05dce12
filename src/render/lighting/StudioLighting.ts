import { Color, Vector3 } from 'three';

/** The key light's direction as two angles (radians): around the head, and above the horizon. */
export interface KeyLightAngles {
  readonly azimuth: number;
  readonly elevation: number;
}

export const DEFAULT_KEY_LIGHT: KeyLightAngles = { azimuth: 0.85, elevation: 0.55 };

/**
 * The studio's lights as shader uniforms, shared by reference by every
 * material (hair, skin, shadow passes): a key light the user can move, a
 * cool fill from the other side, and a sky/ground ambient. `version` counts
 * changes to the key light, which is all the shadow maps depend on.
 */
export class StudioLighting {
  readonly uniforms = {
    uLightDirection: { value: new Vector3() },
    uLightColour: { value: new Color(1, 0.95, 0.88).multiplyScalar(1.3) },
    uFillDirection: { value: new Vector3(-0.8, 0.2, 0.5).normalize() },
    uFillColour: { value: new Color(0.55, 0.62, 0.75).multiplyScalar(0.3) },
    uSky: { value: new Color(0.2, 0.2, 0.22) },
    uGround: { value: new Color(0.07, 0.06, 0.055) },
    uAmbient: { value: new Color(0.16, 0.16, 0.17) },
  };
  private angles: KeyLightAngles = DEFAULT_KEY_LIGHT;
  private changes = 0;

  constructor() {
    this.setKeyLight(DEFAULT_KEY_LIGHT);
  }

  get keyLight(): KeyLightAngles {
    return this.angles;
  }

  /** Bumped whenever the key light moves. */
  get version(): number {
    return this.changes;
  }

  /** Unit vector toward the key light. */
  get direction(): Vector3 {
    return this.uniforms.uLightDirection.value;
  }

  setKeyLight(angles: KeyLightAngles): void {
    const elevation = Math.min(Math.PI / 2 - 0.01, Math.max(-Math.PI / 2 + 0.01, angles.elevation));
    this.angles = { azimuth: angles.azimuth, elevation };
    const c = Math.cos(elevation);
    this.uniforms.uLightDirection.value.set(c * Math.sin(angles.azimuth), Math.sin(elevation), c * Math.cos(angles.azimuth));
    this.changes++;
  }
}
