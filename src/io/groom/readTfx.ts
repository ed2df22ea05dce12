import { readFloats } from './floatArrays';
import { checkFileSize, GROOM_LIMITS, GroomError, grouped, plural, type Groom } from './Groom';

/** Bytes of a .tfx header: version, two counts, five array offsets, 32 reserved words. */
export const TFX_HEADER_BYTES = 160;

/** The arrays a .tfx header points at: byte offset in the header, f32 values per item, and whether items are strands or vertices. */
const TFX_ARRAYS = [
  { name: 'vertex positions', field: 'position offset', at: 12, floats: 4, perStrand: false },
  { name: 'strand UVs', field: 'strand UV offset', at: 16, floats: 2, perStrand: true },
  { name: 'vertex UVs', field: 'vertex UV offset', at: 20, floats: 2, perStrand: false },
  { name: 'strand thicknesses', field: 'strand thickness offset', at: 24, floats: 1, perStrand: true },
  { name: 'vertex colours', field: 'vertex colour offset', at: 28, floats: 4, perStrand: false },
] as const;

/**
 * Reads an AMD TressFX .tfx file (TressFXFileFormat.h): a 160-byte header,
 * then arrays wherever its offsets say (0 = absent). Every strand has the
 * same vertex count. Positions are float4, one per vertex (the reference's
 * header comment undersells them); w marks pinned vertices for the
 * simulation and is dropped. UVs are checked to lie in the file but not
 * kept: nothing here uses them.
 */
export function readTfx(bytes: Uint8Array): Groom {
  checkFileSize(bytes, '.tfx');
  if (bytes.length < TFX_HEADER_BYTES) {
    throw new GroomError('header', `The file is ${plural(bytes.length, 'byte')}, too short for the ${TFX_HEADER_BYTES}-byte TressFX header: it is cut short or is not a .tfx file.`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getFloat32(0, true);
  // Any TressFX version from 1 on is read (the files seen say 4.0); the check is there to name a file of another kind early.
  if (!(version >= 1 && version < 100)) {
    throw new GroomError('version', `The file's version field reads ${version}, which is no TressFX version (the files this app knows say 4): it is damaged or not a .tfx file.`);
  }
  const strandCount = view.getUint32(4, true);
  const perStrand = view.getUint32(8, true);
  if (strandCount === 0) throw new GroomError('strand count', 'The file holds no strands.');
  if (strandCount > GROOM_LIMITS.strands) {
    throw new GroomError('strand count', `The file says ${plural(strandCount, 'strand')}; the app reads up to ${grouped(GROOM_LIMITS.strands)}.`);
  }
  const allowed: readonly number[] = GROOM_LIMITS.tfxVerticesPerStrand;
  if (!allowed.includes(perStrand)) {
    throw new GroomError('vertices per strand', `The file says ${grouped(perStrand)} ${perStrand === 1 ? 'vertex' : 'vertices'} per strand; TressFX strands have ${allowed.join(', ')}.`);
  }
  const pointCount = strandCount * perStrand;
  if (pointCount > GROOM_LIMITS.points) {
    throw new GroomError('point count', `The file says ${plural(strandCount, 'strand')} of ${perStrand} vertices, ${grouped(pointCount)} in all; the app reads up to ${grouped(GROOM_LIMITS.points)}.`);
  }

  // Every array the header names must lie after the header and end inside the file, before any is read.
  const offsets = TFX_ARRAYS.map((a) => {
    const offset = view.getUint32(a.at, true);
    if (offset === 0) return 0;
    const items = a.perStrand ? strandCount : pointCount;
    const end = offset + items * a.floats * 4;
    if (offset < TFX_HEADER_BYTES) {
      throw new GroomError(a.field, `The header puts the ${a.name} at byte ${grouped(offset)}, inside the ${TFX_HEADER_BYTES}-byte header: the file is damaged.`);
    }
    if (end > bytes.length) {
      throw new GroomError(
        a.field,
        `The header puts the ${a.name} of ${plural(strandCount, 'strand')} of ${perStrand} vertices at byte ${grouped(offset)}, which needs the file to be ${grouped(end)} bytes, but it has ${grouped(bytes.length)}: it is cut short.`,
      );
    }
    return offset;
  });
  const [positionsAt, , , thicknessAt, coloursAt] = offsets as [number, number, number, number, number];
  if (positionsAt === 0) throw new GroomError('position offset', 'The header gives no vertex positions, so the file holds no strands to import.');

  const firstPoint = new Uint32Array(strandCount + 1);
  for (let s = 0; s <= strandCount; s++) firstPoint[s] = s * perStrand;
  const points = readFloats(view, { offset: positionsAt, items: pointCount, stride: 4, components: 'xyz', field: 'positions', noun: 'Vertex', firstPoint });
  const colours = coloursAt
    ? readFloats(view, { offset: coloursAt, items: pointCount, stride: 4, components: 'rgb', field: 'colours', noun: 'The colour of vertex', firstPoint })
    : undefined;
  let thickness: Float32Array | undefined;
  if (thicknessAt) {
    const perStrandThickness = readFloats(view, { offset: thicknessAt, items: strandCount, stride: 1, components: '', field: 'strand thickness', noun: 'The thickness of strand' });
    // Per strand in the file, per point in a Groom: each strand's value given to all its points.
    thickness = new Float32Array(pointCount);
    for (let s = 0; s < strandCount; s++) thickness.fill(perStrandThickness[s]!, s * perStrand, (s + 1) * perStrand);
  }
  return { format: 'tfx', strandCount, firstPoint, points, ...(thickness && { thickness }), ...(colours && { colours }) };
}
