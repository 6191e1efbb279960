import { DeveloperError, GregorianDate, JulianDate } from "cesium";

/** A time the field accepts: a Cesium JulianDate, a Date, or ms since 1970 UTC. */
export type FieldTime = JulianDate | Date | number;

const scratchGregorian = new GregorianDate();

/**
 * Milliseconds since 1970 UTC of `time`. JulianDates are converted through
 * UTC (Cesium keeps them in TAI), as the manifest's times are UTC.
 *
 * @param parameter - Named in the error for a time of another type.
 * Performance: no allocation, so it can run per frame.
 */
export function toTimeMs(time: FieldTime, parameter: string): number {
  if (typeof time === "number") return time;
  if (time instanceof Date) return time.getTime();
  if (time instanceof JulianDate) {
    const g = JulianDate.toGregorianDate(time, scratchGregorian);
    // Date cannot hold a leap second: repeat second 59, as JulianDate.toDate does.
    const second = g.isLeapSecond ? g.second - 1 : g.second;
    return Date.UTC(g.year, g.month - 1, g.day, g.hour, g.minute, second) + g.millisecond;
  }
  throw new DeveloperError(
    `${parameter} must be a JulianDate, a Date or a number of ms since 1970, got ${typeof time}.`,
  );
}
