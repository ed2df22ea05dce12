/** Groom brushes: each dab is an op over the key strands under it (see BrushDab and strandsUnderBrush). */
export { ROOT_FALLOFFS, type BrushDab, type RootFalloff, type StrokeDab } from './BrushDab';
export { combStrands } from './combStrands';
export { cutStrands } from './cutStrands';
export { eraseScalp } from './eraseScalp';
export { GROW_RATE, growFactor, growStrands, type GrowDab } from './growStrands';
export { PINCH_RATE, pinchStrands } from './pinchStrands';
export { puffStrands } from './puffStrands';
export { BRUSH_LIFT, MIN_KEY_STRAND_LENGTH } from './settleKeyStrand';
export { nearestHeadTriangle, SLIDE_CLEARANCE, slideRoots } from './slideRoots';
export { smoothStrands } from './smoothStrands';
export { snakeHookStrands } from './snakeHookStrands';
export { DEPTH_MARGIN, rootFalloff, SAMPLE_SPACING, sampleAhead, strandsUnderBrush, type StrandUnderBrush } from './strandsUnderBrush';
