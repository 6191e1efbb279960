// How much simulated time each frame advances: clock-driven while the clock moves, speedFactor × wall time
// while it stands still, once per frame, clamped, and a reset when the clock runs backwards.
import { SimulationClock } from "../../../../lib/particles/simulationClock";

const options = { speedFactor: 1800, clockDriven: true, maximumStepS: 3600 };

test("the first frame steps by 0; later frames by speedFactor × wall seconds while the clock stands still", () => {
  const clock = new SimulationClock();
  expect(clock.advance(1, 1000, 0, options)).toMatchObject({ dtS: 0, reset: false });
  expect(clock.advance(2, 1000, 1000 / 60, options)?.dtS).toBeCloseTo(30, 9);
  // Half the frame rate, twice the step: the motion per wall second does not depend on the frame rate.
  expect(clock.advance(3, 1000, 1000 / 60 + 1000 / 30, options)?.dtS).toBeCloseTo(60, 9);
});

test("a second update in the same frame (pick passes, several viewports) does not step again", () => {
  const clock = new SimulationClock();
  clock.advance(1, 0, 0, options);
  expect(clock.advance(2, 0, 100, options)?.dtS).toBeCloseTo(180, 9);
  expect(clock.advance(2, 0, 200, options)).toBeUndefined();
});

test("while the clock moves the step is the clock's delta, and it follows the clock", () => {
  const clock = new SimulationClock();
  clock.advance(1, 0, 0, options);
  expect(clock.advance(2, 600_000, 16, options)).toMatchObject({ dtS: 600, followsClock: true });
  expect(clock.advance(3, 600_000, 32, { ...options, clockDriven: false })).toMatchObject({ followsClock: false });
});

test("steps are clamped to maximumStepS; a clock running backwards asks for a reset", () => {
  const clock = new SimulationClock();
  clock.advance(1, 0, 0, options);
  expect(clock.advance(2, 86_400_000, 16, options)?.dtS).toBe(3600);
  expect(clock.advance(3, 0, 32, options)).toMatchObject({ reset: true, dtS: 0 });
  expect(clock.advance(4, 0, 10_000_032, options)?.dtS).toBe(3600);
});

test("restart() makes the next frame step by 0 (after show turns back on)", () => {
  const clock = new SimulationClock();
  clock.advance(1, 0, 0, options);
  clock.restart();
  expect(clock.advance(2, 0, 60_000, options)?.dtS).toBe(0);
});
