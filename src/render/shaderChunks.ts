import { ShaderChunk } from 'three';
import hairFrame from '../../shaders/chunks/hair_frame.glsl?raw';
import hairHash from '../../shaders/chunks/hair_hash.glsl?raw';
import hairKajiyaKay from '../../shaders/chunks/hair_kajiya_kay.glsl?raw';
import hairMarschner from '../../shaders/chunks/hair_marschner.glsl?raw';
import hairPoints from '../../shaders/chunks/hair_points.glsl?raw';
import hairRibbon from '../../shaders/chunks/hair_ribbon.glsl?raw';
import hairShadow from '../../shaders/chunks/hair_shadow.glsl?raw';

/**
 * Our GLSL chunks, registered beside three's own so shaders can
 * `#include <hair_…>`. Every chunk name starts with `hair_`.
 */
const CHUNKS: Record<string, string> = {
  hair_frame: hairFrame,
  hair_hash: hairHash,
  hair_kajiya_kay: hairKajiyaKay,
  hair_marschner: hairMarschner,
  hair_points: hairPoints,
  hair_ribbon: hairRibbon,
  hair_shadow: hairShadow,
};

let registered = false;

export function registerShaderChunks(): void {
  if (registered) return;
  const chunks = ShaderChunk as unknown as Record<string, string>;
  for (const [name, source] of Object.entries(CHUNKS)) chunks[name] = source;
  registered = true;
}
