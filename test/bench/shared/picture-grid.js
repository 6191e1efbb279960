// @ts-check
// The benchmarks' figures: rendered pictures (RGBA rows from the top, all width × height) laid out in a grid and
// encoded as one PNG, `gap` white pixels between them.
import { PNG } from "pngjs";

/**
 * @param {ArrayLike<number>[][]} rows the pictures, a row of the grid each
 * @param {number} width @param {number} height of every picture @param {number} [gap]
 * @returns {Buffer} the PNG file
 */
export function pictureGrid(rows, width, height, gap = 0) {
  const columns = Math.max(...rows.map((row) => row.length));
  const grid = new PNG({ width: columns * (width + gap) - gap, height: rows.length * (height + gap) - gap });
  grid.data.fill(255);
  rows.forEach((row, r) => {
    row.forEach((rgba, c) => {
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          const from = 4 * (x + width * y);
          const to = 4 * (c * (width + gap) + x + grid.width * (r * (height + gap) + y));
          for (let k = 0; k < 3; k++) grid.data[to + k] = rgba[from + k];
          grid.data[to + 3] = 255;
        }
      }
    });
  });
  return PNG.sync.write(grid);
}
