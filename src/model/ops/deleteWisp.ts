import { deepFreeze } from '../deepFreeze';
import type { HairStyle, WispId } from '../HairStyle';
import { requireWisp } from './opChecks';

/** Removes the wisp; its triangles become free. The other wisps keep their order and identity. */
export function deleteWisp(style: HairStyle, { wispId }: { readonly wispId: WispId }): HairStyle {
  const index = requireWisp('deleteWisp', style, wispId);
  return deepFreeze({ ...style, wisps: style.wisps.filter((_, i) => i !== index) });
}
