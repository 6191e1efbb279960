// A visible message on the page, for what a user must know: no WebGL2, tiles that failed to load.

/** @param {string} text */
export function showMessage(text) {
  const element = document.getElementById("message");
  if (!element) return;
  element.textContent = text;
  element.hidden = false;
}
