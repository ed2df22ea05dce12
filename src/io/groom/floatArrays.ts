import { GroomError, grouped, strandOfPoint } from './Groom';

/**
 * f32 arrays out of a strand file, from any offset. A .hair file's points
 * start 2 × strandCount bytes after its header, which for an odd strand
 * count is not a multiple of 4, so a Float32Array on the file's buffer would
 * throw: everything goes through a DataView, which also fixes the byte order
 * on any machine.
 */
export interface FloatArray {
  /** Byte offset of the first value; the caller has checked the whole array lies inside the file. */
  readonly offset: number;
  /** Items (points, strands) in the array. */
  readonly items: number;
  /** f32 values per item in the file (4 for TressFX's float4, whose last value is dropped). */
  readonly stride: number;
  /** Names of the values kept per item, in order ("xyz", "rgb"); "" for a single unnamed value. */
  readonly components: string;
  /** How the field is named in errors: "points" gives "points[42].y". */
  readonly field: string;
  /** How an item is named to people, before its index: "Point", "The thickness of point". */
  readonly noun: string;
  /** When items are points, the strands' first points, so that a message can say which strand. */
  readonly firstPoint?: Uint32Array;
  /** Or the one strand all the items belong to. */
  readonly strand?: number;
  /** The first item's number in errors, when the array is part of a larger one (0 unless said). */
  readonly firstItem?: number;
}

/**
 * The kept values of every item, refused at the first that is not finite
 * (NaN or ±infinity); into `out` from index `outAt` when given.
 */
export function readFloats(view: DataView, spec: FloatArray, out?: Float32Array, outAt = 0): Float32Array {
  const keep = Math.max(1, spec.components.length);
  out ??= new Float32Array(spec.items * keep);
  let at = spec.offset;
  let o = outAt;
  const skip = (spec.stride - keep) * 4;
  for (let i = 0; i < spec.items; i++) {
    for (let c = 0; c < keep; c++) {
      const v = view.getFloat32(at, true);
      if (!Number.isFinite(v)) throw notFinite(spec, i, c, v);
      out[o++] = v;
      at += 4;
    }
    at += skip;
  }
  return out;
}

function notFinite(spec: FloatArray, index: number, component: number, value: number): GroomError {
  const item = index + (spec.firstItem ?? 0);
  const name = spec.components.charAt(component);
  const field = `${spec.field}[${item}]${name ? `.${name}` : ''}`;
  const s = spec.firstPoint ? strandOfPoint(spec.firstPoint, item) : spec.strand;
  const strand = s === undefined ? '' : ` (in strand ${grouped(s)})`;
  const what = name ? `has ${name} = ${value}` : `is ${value}`;
  return new GroomError(field, `${spec.noun} ${grouped(item)}${strand} ${what}, but every number must be finite: the file is damaged.`);
}
