import * as v from 'valibot';
import { deepFreeze } from '../deepFreeze';
import { describeIssue } from '../describeIssue';
import type { HairStyle, Wisp, WispId } from '../HairStyle';
import { MAX_MODIFIERS, type Modifier, type ModifierType } from '../modifiers';
import { modifierSchema } from '../styleSchema';
import { OpError } from './OpError';
import { requireWisp } from './opChecks';

/**
 * Edits of the selected wisps' modifier stacks. Every op takes the wisps it
 * works on and applies the same change to each: a value set in the panel
 * edits every selected wisp. A modifier is named by its place in the stack
 * and its type, so a wisp whose stack differs there is left as it is
 * (selected wisps need not share a stack). Each returns the same style when
 * nothing changes, and shares every wisp it does not touch, so only the
 * changed wisps grow again.
 */

/** A whole modifier checked against the document's limits (the validator's own rules), frozen. */
export function requireModifier(op: string, value: unknown): Modifier {
  const parsed = v.safeParse(modifierSchema, value, { abortEarly: true });
  if (!parsed.success) {
    const { message } = describeIssue(parsed.issues[0]);
    throw new OpError(op, `the modifier ${message.replace(/^the style /, '')}`);
  }
  return deepFreeze(parsed.output as Modifier);
}

function editWisps(op: string, style: HairStyle, wispIds: readonly WispId[], edit: (stack: readonly Modifier[], wisp: Wisp) => readonly Modifier[] | null): HairStyle {
  const indices = new Set(wispIds.map((id) => requireWisp(op, style, id)));
  let changed = false;
  const wisps = style.wisps.map((wisp, w) => {
    if (!indices.has(w)) return wisp;
    const next = edit(wisp.modifiers, wisp);
    if (next === null || next === wisp.modifiers) return wisp;
    changed = true;
    return { ...wisp, modifiers: next };
  });
  return changed ? deepFreeze({ ...style, wisps }) : style;
}

/** Appends `modifier` to each wisp's stack (one that is full keeps its stack: the panel says so). */
export function addModifier(style: HairStyle, { wispIds, modifier }: { readonly wispIds: readonly WispId[]; readonly modifier: Modifier }): HairStyle {
  const OP = 'addModifier';
  const checked = requireModifier(OP, modifier);
  return editWisps(OP, style, wispIds, (stack) => (stack.length >= MAX_MODIFIERS ? null : [...stack, checked]));
}

/** Removes the modifier at `index` from each wisp whose stack has one of `type` there. */
export function removeModifier(style: HairStyle, { wispIds, index, type }: { readonly wispIds: readonly WispId[]; readonly index: number; readonly type: ModifierType }): HairStyle {
  return editWisps('removeModifier', style, wispIds, (stack) => (stack[index]?.type === type ? stack.filter((_, i) => i !== index) : null));
}

/** Moves the modifier at `from` to `to` in each wisp whose stack has one of `type` at `from` and a place `to`. */
export function moveModifier(
  style: HairStyle,
  { wispIds, from, to, type }: { readonly wispIds: readonly WispId[]; readonly from: number; readonly to: number; readonly type: ModifierType },
): HairStyle {
  return editWisps('moveModifier', style, wispIds, (stack) => {
    if (from === to || stack[from]?.type !== type || to < 0 || to >= stack.length) return null;
    const next = stack.slice();
    const [moved] = next.splice(from, 1);
    next.splice(to, 0, moved!);
    return next;
  });
}

/**
 * Sets some fields of the modifier at `index` (of `type`) in each wisp:
 * the other fields keep each wisp's own values. The result is checked like
 * a file's, so an out-of-range value is refused with the field's name.
 */
export function editModifier(
  style: HairStyle,
  { wispIds, index, type, changes }: { readonly wispIds: readonly WispId[]; readonly index: number; readonly type: ModifierType; readonly changes: Readonly<Record<string, unknown>> },
): HairStyle {
  const OP = 'editModifier';
  if ('type' in changes && changes['type'] !== type) throw new OpError(OP, 'a modifier cannot change its type (remove it and add another)');
  return editWisps(OP, style, wispIds, (stack) => {
    const old = stack[index];
    if (old?.type !== type) return null;
    const next = requireModifier(OP, { ...old, ...changes });
    if (JSON.stringify(next) === JSON.stringify(old)) return null;
    return stack.map((m, i) => (i === index ? next : m));
  });
}

/** Sets the stack new wisps start with (Fill, New wisp). */
export function setDefaultModifiers(style: HairStyle, { modifiers }: { readonly modifiers: readonly Modifier[] }): HairStyle {
  const OP = 'setDefaultModifiers';
  if (modifiers.length > MAX_MODIFIERS) throw new OpError(OP, `a stack holds at most ${MAX_MODIFIERS} modifiers`);
  const checked = modifiers.map((m) => requireModifier(OP, m));
  if (JSON.stringify(checked) === JSON.stringify(style.defaultModifiers)) return style;
  return deepFreeze({ ...style, defaultModifiers: checked });
}
