/**
 * The work a piece of code does, counted from outside, for tests that guard
 * "hostile input does not make us do unbounded work" without a stopwatch
 * (a timing bound flakes on a busy machine; a count does not).
 *
 * While `run` runs, the global typed-array and ArrayBuffer constructors are
 * wrapped so that every buffer made through them (`new X(n)`, `X.from`,
 * `X.of`; not `slice`/`subarray`, which make theirs through the species of
 * an array that already exists) is counted with its size — the size asked
 * for, counted even when the allocation then fails — and DataView's getters
 * count the values read. Code that captured a constructor before (a
 * library's `const u8 = Uint8Array`) is not seen, and plain JS arrays are
 * not counted.
 */
export interface Work {
  /** Buffers made. */
  allocations: number;
  /** Their bytes in all. */
  allocatedBytes: number;
  /** The largest one's bytes. */
  largestAllocation: number;
  /** Values read through a DataView's getters. */
  dataViewReads: number;
}

export type Outcome<T> = { threw: false; value: T } | { threw: true; error: unknown };

const TYPED_ARRAYS = [
  'Int8Array',
  'Uint8Array',
  'Uint8ClampedArray',
  'Int16Array',
  'Uint16Array',
  'Int32Array',
  'Uint32Array',
  'Float32Array',
  'Float64Array',
  'BigInt64Array',
  'BigUint64Array',
] as const;
const GETTERS = ['getInt8', 'getUint8', 'getInt16', 'getUint16', 'getInt32', 'getUint32', 'getFloat32', 'getFloat64', 'getBigInt64', 'getBigUint64'] as const;

let counting = false;

/** Wraps the constructors and getters; returns the function that puts them back. */
function install(work: Work): () => void {
  if (counting) throw new Error('countWork cannot be nested');
  counting = true;
  const g = globalThis as unknown as Record<string, unknown>;
  const saved: Array<() => void> = [];
  const record = (bytes: number): void => {
    work.allocations++;
    work.allocatedBytes += bytes;
    work.largestAllocation = Math.max(work.largestAllocation, bytes);
  };
  for (const name of [...TYPED_ARRAYS, 'ArrayBuffer'] as const) {
    const original = g[name] as (new (...args: unknown[]) => { byteLength: number }) & { BYTES_PER_ELEMENT?: number };
    const perItem = original.BYTES_PER_ELEMENT ?? 1;
    g[name] = new Proxy(original, {
      construct(target, args: unknown[], newTarget) {
        const first = args[0];
        // A view on a buffer that exists allocates nothing; a length is counted before it is tried.
        if (first instanceof ArrayBuffer || (typeof SharedArrayBuffer !== 'undefined' && first instanceof SharedArrayBuffer)) {
          return Reflect.construct(target, args, newTarget) as object;
        }
        if (typeof first === 'number' || first === undefined) {
          record(Number(first ?? 0) * perItem);
          return Reflect.construct(target, args, newTarget) as object;
        }
        const made = Reflect.construct(target, args, newTarget) as { byteLength: number };
        record(made.byteLength);
        return made;
      },
    });
    saved.push(() => (g[name] = original));
  }
  const proto = DataView.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
  for (const name of GETTERS) {
    const original = proto[name]!;
    proto[name] = function (this: DataView, ...args: unknown[]) {
      work.dataViewReads++;
      return original.apply(this, args);
    };
    saved.push(() => (proto[name] = original));
  }
  return () => {
    for (const restore of saved) restore();
    counting = false;
  };
}

const none = (): Work => ({ allocations: 0, allocatedBytes: 0, largestAllocation: 0, dataViewReads: 0 });

/** Runs `run`, counting its work; what it returned or threw comes back beside the count. */
export function countWork<T>(run: () => T): { work: Work; outcome: Outcome<T> } {
  const work = none();
  const restore = install(work);
  try {
    return { work, outcome: { threw: false, value: run() } };
  } catch (error) {
    return { work, outcome: { threw: true, error } };
  } finally {
    restore();
  }
}

/** countWork for an async `run` (nothing else should allocate while it is awaited). */
export async function countWorkAsync<T>(run: () => Promise<T>): Promise<{ work: Work; outcome: Outcome<T> }> {
  const work = none();
  const restore = install(work);
  try {
    return { work, outcome: { threw: false, value: await run() } };
  } catch (error) {
    return { work, outcome: { threw: true, error } };
  } finally {
    restore();
  }
}

/** What `run` threw, with the work it did before; fails if it did not throw. */
export function thrownWithWork(run: () => unknown): { work: Work; error: unknown } {
  const { work, outcome } = countWork(run);
  if (!outcome.threw) throw new Error('expected it to throw');
  return { work, error: outcome.error };
}

/**
 * An array that counts reads of its items (index keys), to show that code
 * looked at its length and not its contents. `reads()` is the count so far.
 */
export function countingArray<T>(items: T[]): { array: T[]; reads: () => number } {
  let reads = 0;
  const array = new Proxy(items, {
    get(target, key, receiver) {
      if (typeof key === 'string' && /^(0|[1-9]\d*)$/.test(key)) reads++;
      return Reflect.get(target, key, receiver) as unknown;
    },
  });
  return { array, reads: () => reads };
}
