import type { WispId } from '../model/HairStyle';

/** The key the imported groom's strands are held under beside the styled wisps. */
export const GROOM_KEY = '__imported-groom' as WispId;

/** File names the groom importer takes (the readers decide by extension). */
export const GROOM_EXTENSIONS = ['.hair', '.tfx', '.data'] as const;

export function isGroomFile(name: string): boolean {
  const lower = name.toLowerCase();
  return GROOM_EXTENSIONS.some((ext) => lower.endsWith(ext));
}
