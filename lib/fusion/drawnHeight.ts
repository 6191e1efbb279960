/**
 * How data heights become drawn heights, shared by both layers so that fused
 * particles sit where the volume draws the same height: drawn = scale · h + offset,
 * the layer's exaggeration first, then the scene's vertical exaggeration about its
 * relative height.
 */

/**
 * The default exaggeration of both layers: a typhoon is ~15 km deep and ~1000 km wide, so at 1× its vertical
 * structure is a few pixels thick in any regional view; 30× shows it in the paper's proportions (Fig. 10).
 */
export const DEFAULT_HEIGHT_EXAGGERATION = 30;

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
