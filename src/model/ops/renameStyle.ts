import { deepFreeze } from '../deepFreeze';
import type { HairStyle } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';

const OP = 'renameStyle';

/** Gives the style a new name (any text: it is only ever shown as text). Same name: the same document. */
export function renameStyle(style: HairStyle, { name }: { readonly name: string }): HairStyle {
  if (typeof name !== 'string') throw new OpError(OP, 'the name must be text');
  const trimmed = name.trim();
  if (trimmed.length > LIMITS.nameLength) throw new OpError(OP, `a name may have at most ${LIMITS.nameLength} characters (this one has ${trimmed.length})`);
  if (trimmed === style.name) return style;
  return deepFreeze({ ...style, name: trimmed });
}
