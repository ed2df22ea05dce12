import { setText } from './domWrites';

/** Where the status line's text comes from, and when it may have changed. */
export interface StatusSource {
  text(): string;
  subscribe(listener: () => void): () => void;
}

/** One line at the bottom of the studio saying what is loaded and selected. */
export class StatusBar {
  constructor(element: HTMLElement, source: StatusSource) {
    const show = (): void => {
      setText(element, source.text());
    };
    source.subscribe(show);
    show();
  }
}
