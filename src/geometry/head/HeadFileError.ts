/** Why a head mesh (from a file, or kept in the browser) could not be read or used; the message is for people. */
export class HeadFileError extends Error {
  override readonly name = 'HeadFileError';
}

/** 2000000 → "2,000,000": counts in messages read like prose. */
export function count(n: number): string {
  return n.toLocaleString('en-US');
}
