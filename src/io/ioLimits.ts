/**
 * Sizes of what may come in from outside, checked before it is read: a
 * style file or pasted text, a share link, the autosaved state. The style
 * itself is then held to the document's LIMITS by the validator.
 */
export const IO_LIMITS = Object.freeze({
  /** Bytes of a style file or of pasted style text (the largest valid style is about 12 MB of JSON). */
  styleFileBytes: 16 * 1024 * 1024,
  /** Characters after `#s=` in a share link (browsers take about 2 MB in an address). */
  linkChars: 2 * 1024 * 1024,
  /** Bytes a link's data may inflate to (deflate can expand 1,000-fold: this stops a small bomb). */
  linkInflatedBytes: 16 * 1024 * 1024,
  /** Characters of the autosaved record (the document and its undo history). */
  autosaveChars: 64 * 1024 * 1024,
});
