/**
 * How data heights become drawn heights, shared by both layers so that fused
 * particles sit where the volume draws the same height: drawn = scale · h + offset,
 * the layer's exaggeration first, then the scene's vertical exaggeration about its
 * relative height. The volume and the particles own it together, so it lives in
 * neither of their folders nor in lib/fusion/.
 */
import { numberOption, type OptionSpec } from "../options/optionTable";

/**
 * The default exaggeration of both layers: a typhoon is ~15 km deep and ~1000 km wide, so at 1× its vertical
 * structure is a few pixels thick in any regional view; 30× shows it in the paper's proportions (Fig. 10).
 */
export const DEFAULT_HEIGHT_EXAGGERATION = 30;

/**
 * The `heightExaggeration` option of both layers, one definition: default {@link DEFAULT_HEIGHT_EXAGGERATION},
 * accepted range [0.001, 10 000]. Zero is refused because the mapping must be invertible: the volume turns drawn
 * heights back into data heights (its shader's height lookup and `pick()` divide by the scale), and at 0 its box has
 * no thickness and draws nothing; particles at 0 would all lie on the ellipsoid, under the globe's depth and off any
 * volume they should fuse with.
 */
export const HEIGHT_EXAGGERATION_OPTION: OptionSpec<number, unknown> = numberOption(
  DEFAULT_HEIGHT_EXAGGERATION,
  0.001,
  1e4,
);

/** Writes (scale, offset) into `result` (anything with x and y) and returns it. No allocation. */
export function drawnHeightMap<T extends { x: number; y: number }>(
  exaggeration: number,
  sceneExaggeration: number,
  sceneRelativeHeightM: number,
  result: T,
): T {
  result.x = exaggeration * sceneExaggeration;
  result.y = sceneRelativeHeightM * (1 - sceneExaggeration);
  return result;
}
