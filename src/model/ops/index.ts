/** The document's edits: pure `(style, args) => style`; each returns the same style when nothing changes and shares every wisp it does not touch. */
export { createWisp, type CreateWispArgs } from './createWisp';
export { deleteWisp } from './deleteWisp';
export { insertControlPoint, type InsertControlPointArgs } from './insertControlPoint';
export { moveControlPoint, type MoveControlPointArgs } from './moveControlPoint';
export { OpError } from './OpError';
export { removeControlPoint } from './removeControlPoint';
export { setDensity, type SetDensityArgs } from './setDensity';
export { setHairParams } from './setHairParams';
export { setWispParams } from './setWispParams';
export { setWispTriangles, type SetWispTrianglesArgs } from './setWispTriangles';
