/** The document's edits: pure `(style, args) => style`; each returns the same style when nothing changes and shares every wisp it does not touch. */
export { combKeyStrand, combWisps } from './combWisps';
export { copyKeyStrand, type KeyStrandShape } from './copyKeyStrand';
export { createWisp, type CreateWispArgs } from './createWisp';
export { deleteWisp } from './deleteWisp';
export { duplicateWisp, type DuplicateWispArgs } from './duplicateWisp';
export { insertControlPoint, type InsertControlPointArgs } from './insertControlPoint';
export { mirrorWisp, type MirrorWispArgs } from './mirrorWisp';
export { moveControlPoint, type MoveControlPointArgs } from './moveControlPoint';
export { OpError } from './OpError';
export { pasteKeyStrand, type PasteKeyStrandArgs } from './pasteKeyStrand';
export { mirrorTwin, onSymmetryPlane, reflectOntoTwin, type ReflectOntoTwinArgs } from './reflectOntoTwin';
export { removeControlPoint } from './removeControlPoint';
export { setDensity, type SetDensityArgs } from './setDensity';
export { renameStyle } from './renameStyle';
export { setHairParams } from './setHairParams';
export { setWispParams } from './setWispParams';
export { setWispTriangles, type SetWispTrianglesArgs } from './setWispTriangles';
export { addModifier, editModifier, moveModifier, removeModifier, requireModifier, setDefaultModifiers } from './modifierStack';
