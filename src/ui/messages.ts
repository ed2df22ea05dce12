/** Shows a blocking message in the middle of the studio (title and explanation, plain text). */
export function showMessage(element: HTMLElement, title: string, text: string): void {
  const heading = document.createElement('h1');
  heading.textContent = title;
  const body = document.createElement('p');
  body.textContent = text;
  element.replaceChildren(heading, body);
  element.hidden = false;
}
