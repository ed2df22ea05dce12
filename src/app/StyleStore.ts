import type { HairStyle } from '../model/HairStyle';

export type StyleListener = (style: HairStyle, previous: HairStyle) => void;

/**
 * Holds the current style document. Every change is a whole new document
 * (made by an op); listeners compare by identity to see what changed.
 */
export class StyleStore {
  private readonly listeners = new Set<StyleListener>();

  constructor(private style: HairStyle) {}

  get current(): HairStyle {
    return this.style;
  }

  set(next: HairStyle): void {
    if (next === this.style) return;
    const previous = this.style;
    this.style = next;
    for (const listener of this.listeners) listener(next, previous);
  }

  subscribe(listener: StyleListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
