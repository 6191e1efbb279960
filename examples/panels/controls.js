// Binds the panels' form elements to primitive properties. A control is described once (element, URL name,
// how to read the primitive, how to set it), so the panel, the URL state and the tests all see the same value.

/**
 * @typedef {object} Control
 * @property {string} id the form element's id
 * @property {string} param its name in the URL state
 * @property {() => string} read the primitive's value, as the element holds it
 * @property {(value: string) => void} apply sets the primitive from the element's value
 * @property {(value: string) => string} [format] the text of the element's `<output for>`, if any
 * @property {() => boolean} [enabled] false disables the element (an option that does nothing in this state)
 */

/** The element's value as a string: "true"/"false" for a checkbox, comma-separated for a multiple select. */
function valueOf(element) {
  if (element.type === "checkbox") return String(element.checked);
  if (element.multiple) return [...element.selectedOptions].map((option) => option.value).join(",");
  return element.value;
}

function setValue(element, value) {
  if (element.type === "checkbox") element.checked = value === "true";
  else if (element.multiple) {
    const chosen = value.split(",");
    for (const option of element.options) option.selected = chosen.includes(option.value);
  } else element.value = value;
}

/**
 * Shows each control's value, applies the ones `saved` names (a shared URL) and calls `onChange` after every edit.
 * A saved value the library rejects is reported on the console and the control keeps the primitive's value.
 * @param {Control[]} controls
 * @param {URLSearchParams} saved
 * @param {() => void} onChange
 * @returns {{ values: () => Record<string, string> }} the controls' current values by URL name
 */
export function bindControls(controls, saved, onChange) {
  const bound = controls.map((control) => ({
    control,
    element: document.getElementById(control.id),
    output: document.querySelector(`output[for="${control.id}"]`),
  }));
  const refresh = () => {
    for (const { control, element, output } of bound) {
      if (output) output.value = control.format ? control.format(valueOf(element)) : valueOf(element);
      if (control.enabled) element.disabled = !control.enabled();
    }
  };
  for (const { control, element } of bound) {
    setValue(element, control.read());
    if (saved.has(control.param)) {
      try {
        setValue(element, saved.get(control.param));
        control.apply(valueOf(element));
      } catch (error) {
        console.warn(`Ignored ${control.param}=${saved.get(control.param)} from the URL: ${error.message}`);
        setValue(element, control.read());
      }
    }
    // Sliders apply while dragged; selects and checkboxes fire only "change".
    element.addEventListener(element.type === "range" ? "input" : "change", () => {
      control.apply(valueOf(element));
      refresh();
      onChange();
    });
  }
  refresh();
  return { values: () => Object.fromEntries(bound.map(({ control, element }) => [control.param, valueOf(element)])) };
}

/**
 * Fills a `<select>` with options.
 * @param {string} id
 * @param {{ value: string, label?: string }[]} options
 */
export function fillSelect(id, options) {
  document.getElementById(id).replaceChildren(
    ...options.map(({ value, label }) => {
      const option = document.createElement("option");
      option.value = value;
      option.textContent = label ?? value;
      return option;
    }),
  );
}
