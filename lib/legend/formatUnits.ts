/**
 * Units as people read them. NetCDF files spell units for machines, in UDUNITS or CF syntax (`m s**-1`, `m s-1`,
 * `m.s-1`, `m/s`); legends and readouts print them with superscript powers (`m s⁻¹`).
 */

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  "-": "⁻",
  "0": "⁰",
  "1": "¹",
  "2": "²",
  "3": "³",
  "4": "⁴",
  "5": "⁵",
  "6": "⁶",
  "7": "⁷",
  "8": "⁸",
  "9": "⁹",
};

/** One factor of a UDUNITS product: a symbol and an optional integer power (`s**-1`, `s^-1`, `s-1`, `m2`). */
const FACTOR = /^([A-Za-z%]+)(?:(?:\*\*|\^)?([+-]?\d+))?$/;

/** The factors of one side of a quotient, or null when a part is not a symbol with a power. */
function parseProduct(text: string, sign: 1 | -1): { symbol: string; power: number }[] | null {
  // `*` and `.` multiply as a space does; `**` is a power, so it is set apart first.
  const parts = text.replace(/\*\*/g, "^").split(/[\s.*·]+/);
  const factors = [];
  for (const part of parts) {
    const match = FACTOR.exec(part);
    if (match === null) return null;
    factors.push({ symbol: match[1], power: sign * Number(match[2] ?? 1) });
  }
  return factors;
}

/**
 * Formats a units string for people: UDUNITS and CF products and powers become symbols separated by spaces with
 * superscript powers, so `m s**-1`, `m s-1`, `m.s-1`, `m s^-1` and `m/s` all read `m s⁻¹`, and `m**2 s**-2` reads
 * `m² s⁻²`. Single symbols (`Pa`, `K`, `m`, `hPa`) are kept; CF's dimensionless `1` gives `""`. Anything else (a
 * reference time such as `hours since 1900-01-01`, `degrees_north`, a string already formatted) is returned
 * unchanged, so formatting twice is harmless.
 *
 * @param units - The units attribute of a variable, e.g. `TyphoonField.variables.speed.units`.
 * @returns The units to print after a number.
 * @example
 * formatUnits("m s**-1"); // "m s⁻¹"
 * formatUnits("Pa s-1"); // "Pa s⁻¹"
 * formatUnits("hours since 1900-01-01"); // unchanged
 */
export function formatUnits(units: string): string {
  const text = units.trim();
  if (text === "1") return "";
  const sides = text.split("/");
  if (text === "" || sides.length > 2 || sides.some((side) => side.trim() === "")) return units;
  const numerator = parseProduct(sides[0].trim(), 1);
  const denominator = sides.length === 2 ? parseProduct(sides[1].trim(), -1) : [];
  if (numerator === null || denominator === null) return units;
  return [...numerator, ...denominator]
    .map(({ symbol, power }) =>
      power === 1
        ? symbol
        : symbol +
          String(power)
            .split("")
            .map((character) => SUPERSCRIPT[character])
            .join(""),
    )
    .join(" ");
}
