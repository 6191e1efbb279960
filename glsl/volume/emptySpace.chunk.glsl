// Empty-space skipping (docs/volume.md, "Empty-space skipping"): each brick has a coarse grid of cells of
// CELL_TEXELS texels holding the least and greatest value a trilinear read inside the cell can return
// (lib/field/cellRanges.ts), in a range atlas with a slot per brick slot, and the transfer function an index of the
// first texel with opacity at or after each texel. A sample whose cells (where it reads each time step) hold no value
// with opacity adds nothing; the ray march passes over the samples after it that stay in those cells. So does one in
// a page with no brick on the GPU (it reads missing data), over the samples that stay in that page. The CPU twin is
// lib/volume/cpuRayCaster.ts.
//
// Expects, defined before it: CELL_TEXELS (a vec3), TRANSFER_FUNCTION_SIZE, BRICK_PITCH (lib/volume/volumeShaders.ts)
// and glsl/common/bricks.chunk.glsl, glsl/volume/sampling.chunk.glsl.

// Each step's range atlas: RG32F, (min, max) a cell, BRICK_COLUMNS / 8 x BRICK_COLUMNS / 8 cells a brick slot; an
// empty cell holds (+inf, -inf).
uniform highp sampler3D u_cellRanges0;
uniform highp sampler3D u_cellRanges1;
// The first table texel with opacity at or after each texel (TRANSFER_FUNCTION_SIZE where none), R16F.
uniform highp sampler2D u_opaqueAhead;

// The cell of a point in a page with no brick: every such point reads missing data and adds nothing.
const ivec3 ABSENT_CELL = ivec3(-2);

// The range-atlas cell holding a drawn-level texel-space point, read through the page table `pages`, and the cell's
// size in drawn-level texels (larger where a coarser brick draws the point); false where no brick on the GPU does,
// and then the cell is ABSENT_CELL, a page over every height.
bool rangeCellOf(highp sampler2D pages, vec3 texel, out ivec3 cell, out vec3 cellTexels) {
    vec2 atlasTexel;
    float scale;
    bool present = brickAt(pages, texel.xy, u_volumeSize.xy, atlasTexel, scale);
    if (!present) {
        cell = ABSENT_CELL;
        cellTexels = vec3(float(BRICK_COLUMNS), float(BRICK_COLUMNS), u_volumeSize.z);
        return false;
    }
    vec2 slot = floor(atlasTexel / float(BRICK_PITCH));
    vec2 local = clamp(atlasTexel - slot * float(BRICK_PITCH) - 1.0, vec2(0.0), vec2(float(BRICK_COLUMNS) - 0.001));
    ivec2 cellsPerBrick = ivec2(float(BRICK_COLUMNS) / CELL_TEXELS.xy);
    int z = int(floor(clamp(texel.z, 0.0, u_volumeSize.z - 0.001) / CELL_TEXELS.z));
    cell = ivec3(ivec2(slot) * cellsPerBrick + ivec2(floor(local / CELL_TEXELS.xy)), z);
    cellTexels = vec3(CELL_TEXELS.xy / scale, CELL_TEXELS.z);
    return true;
}

// Whether any value in range (min, max) can have opacity under the table, values clamped onto the table's value
// range (minimum, 1 / (maximum - minimum)).
bool rangeMayBeOpaque(vec2 range, vec2 valueRange) {
    if (!(range.x <= range.y)) return false;
    float last = float(TRANSFER_FUNCTION_SIZE - 1);
    float from = floor(clamp((range.x - valueRange.x) * valueRange.y, 0.0, 1.0) * last);
    float to = ceil(clamp((range.y - valueRange.x) * valueRange.y, 0.0, 1.0) * last);
    return texelFetch(u_opaqueAhead, ivec2(int(from), 0), 0).r <= to;
}

// Whether a sample reading the earlier step in cell0 and the later in cell1 may have opacity: a blend of the two
// reads lies between their least and greatest values.
bool cellsMayBeOpaque(ivec3 cell0, ivec3 cell1, vec2 valueRange) {
    vec2 range0 = texelFetch(u_cellRanges0, cell0, 0).rg;
    vec2 range1 = texelFetch(u_cellRanges1, cell1, 0).rg;
    return rangeMayBeOpaque(vec2(min(range0.x, range1.x), max(range0.y, range1.y)), valueRange);
}

// Samples of a path from `texel` moving `speed` texels a sample that stay in the cell of `cellTexels` texels holding
// `texel` (drawn-level texels).
float samplesInCell(vec3 texel, vec3 speed, vec3 cellTexels) {
    vec3 low = floor(texel / cellTexels) * cellTexels;
    float samples = 1.0e30;
    for (int axis = 0; axis < 3; axis++) {
        float v = speed[axis];
        if (v == 0.0) continue;
        float distance = v > 0.0 ? low[axis] + cellTexels[axis] - texel[axis] : texel[axis] - low[axis];
        samples = min(samples, distance / abs(v));
    }
    return samples;
}
