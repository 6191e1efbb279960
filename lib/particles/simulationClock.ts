/**
 * How much simulated time one rendered frame advances the particles.
 *
 * - While the scene's clock moves (frameState.time differs from the last frame) and `clockDriven` is on, a step
 *   is the clock's own delta: the particles trace pathlines through the field as it evolves with the clock.
 * - Otherwise (clock paused, or `clockDriven` off) a step is `speedFactor` × the wall-clock seconds since the
 *   last frame, and the field is sampled at the clock's time.
 *
 * Either way the motion does not depend on the frame rate or the zoom. A step is clamped to `maximumStepS`; a
 * clock that jumps backwards asks for a respawn of every particle (their trails would be wrong).
 */

/** What {@link SimulationClock.advance} decided for this frame. */
export interface FrameStep {
  /** Simulated seconds of this frame's step (0: no step). */
  dtS: number;
  /** True when the step follows the clock, so the field's time moves with it. */
  followsClock: boolean;
  /** True when the particles must be respawned (clock went backwards). */
  reset: boolean;
}

/** Per-primitive state of {@link SimulationClock.advance}; no allocation per frame. */
export class SimulationClock {
  private lastTimeMs = Number.NaN;
  private lastWallMs = Number.NaN;
  private lastFrameNumber = -1;
  private readonly step: FrameStep = { dtS: 0, followsClock: false, reset: false };

  /** Forget the last frame, so the next one steps by 0 (after show turns back on, or a rebuild). */
  restart(): void {
    this.lastTimeMs = Number.NaN;
    this.lastWallMs = Number.NaN;
  }

  /**
   * The step of frame `frameNumber` at clock time `timeMs` and wall time `wallMs`; undefined when this frame was
   * already stepped (Cesium may update a primitive more than once per frame). The result is reused.
   */
  advance(
    frameNumber: number,
    timeMs: number,
    wallMs: number,
    options: { readonly speedFactor: number; readonly clockDriven: boolean; readonly maximumStepS: number },
  ): FrameStep | undefined {
    if (frameNumber === this.lastFrameNumber) return undefined;
    this.lastFrameNumber = frameNumber;
    const step = this.step;
    const clockDeltaS = (timeMs - this.lastTimeMs) / 1000;
    const wallDeltaS = Math.max(0, (wallMs - this.lastWallMs) / 1000);
    this.lastTimeMs = timeMs;
    this.lastWallMs = wallMs;
    step.reset = false;
    step.followsClock = false;
    step.dtS = 0;
    if (Number.isNaN(clockDeltaS)) return step;
    if (options.clockDriven && clockDeltaS !== 0) {
      step.followsClock = true;
      if (clockDeltaS < 0) step.reset = true;
      else step.dtS = Math.min(clockDeltaS, options.maximumStepS);
      return step;
    }
    step.dtS = Math.min(options.speedFactor * wallDeltaS, options.maximumStepS);
    return step;
  }
}
