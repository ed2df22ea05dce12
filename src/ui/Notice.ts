/** A short message over the view that goes away by itself: why an edit was refused, what to do instead. */
export class Notice {
  private readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** The last message shown, kept after it goes away (until clear()). */
  private latest: string | null = null;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('div');
    this.element.id = 'notice';
    this.element.className = 'panel notice';
    this.element.setAttribute('role', 'status');
    this.element.hidden = true;
    parent.appendChild(this.element);
  }

  show(text: string): void {
    this.latest = text;
    this.element.textContent = text;
    this.element.hidden = false;
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => (this.element.hidden = true), 6000);
  }

  /** Takes the message down now (a progress message, say, once the work it followed has failed). */
  clear(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    this.latest = null;
    this.element.hidden = true;
  }

  /** The last message shown, whether or not it is still up (it goes after a few seconds, which a slow frame can outlast). */
  get last(): string | null {
    return this.latest;
  }

  get text(): string | null {
    return this.element.hidden ? null : this.element.textContent;
  }
}
