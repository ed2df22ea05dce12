/** One line at the bottom of the studio saying what is loaded. */
export class StatusBar {
  constructor(private readonly element: HTMLElement) {}

  show(text: string): void {
    this.element.textContent = text;
  }
}
