// Units as people read them: UDUNITS and CF spellings to superscript powers, anything else unchanged.
import { formatUnits } from "../../../../lib/legend/formatUnits";

test.each([
  ["m s**-1", "m s⁻¹"],
  ["m s-1", "m s⁻¹"],
  ["m/s", "m s⁻¹"],
  ["m.s-1", "m s⁻¹"],
  ["m s^-1", "m s⁻¹"],
  ["Pa s**-1", "Pa s⁻¹"],
  ["m**2 s**-2", "m² s⁻²"],
  ["m2 s-2", "m² s⁻²"],
  ["kg m-2 s-1", "kg m⁻² s⁻¹"],
  ["kg/m3", "kg m⁻³"],
  ["kg kg**-1", "kg kg⁻¹"],
  ["Pa", "Pa"],
  ["hPa", "hPa"],
  ["K", "K"],
  ["m", "m"],
  ["%", "%"],
  [" m s-1 ", "m s⁻¹"],
  ["1", ""],
])("%j reads %j", (units, expected) => {
  expect(formatUnits(units)).toBe(expected);
});

test.each(["hours since 1900-01-01 00:00:00.0", "degrees_north", "J/(kg K)", "m/s/s", "10**-3 kg", "", "m s⁻¹"])(
  "%j is not a product of powers and passes unchanged",
  (units) => {
    expect(formatUnits(units)).toBe(units);
  },
);

test("formatting twice gives what formatting once gives", () => {
  for (const units of ["m s**-1", "m**2 s**-2", "Pa", "degrees_north"]) {
    expect(formatUnits(formatUnits(units))).toBe(formatUnits(units));
  }
});
