// Reading a field through its bricks (lib/field/BrickPyramid.ts): each time step lives on the GPU as an atlas of
// bricks of BRICK_COLUMNS x BRICK_COLUMNS texels over every height, of several pyramid levels, each with a one-texel
// border copied from its neighbours (the level's edge texel at its edges), and a page table of one RGBA32F texel per
// brick of the drawn level (the finest the view wants): (x, y, s, 1) such that a drawn-level texel position t reads
// the atlas at t * s + (x, y), s < 1 where a coarser brick draws it; w is 0 where no brick on the GPU does. The border
// makes the hardware's trilinear filter read across brick edges as it reads inside one whole-level texture.
//
// Expects, defined before it: BRICK_COLUMNS (lib/field/brickLayout.ts).

// What a read of a brick not on the GPU returns: infinity, which every isMissing() test takes as missing data, and
// which a blend with any other value keeps missing (infinity or NaN).
float brickMissing() {
    return uintBitsToFloat(0x7f800000u);
}

// The atlas texel position (x, y) of the drawn-level texel position `texel` (x west -> east, y south -> north, in
// texels of a drawn level of `levelSize` columns and rows), clamped onto the level as CLAMP_TO_EDGE clamps, and the
// scale s of the level that draws it (1 the drawn level, 1/2 the next coarser); false where no brick on the GPU does.
bool brickAt(highp sampler2D pages, vec2 texel, vec2 levelSize, out vec2 atlasTexel, out float scale) {
    vec2 inside = clamp(texel, vec2(0.0), levelSize);
    ivec2 pagesAcross = ivec2(ceil(levelSize / float(BRICK_COLUMNS)));
    ivec2 page = min(ivec2(inside / float(BRICK_COLUMNS)), pagesAcross - 1);
    vec4 entry = texelFetch(pages, page, 0);
    scale = entry.z;
    atlasTexel = inside * scale + entry.xy;
    return entry.w > 0.5;
}

bool atlasTexelOf(highp sampler2D pages, vec2 texel, vec2 levelSize, out vec2 atlasTexel) {
    float scale;
    return brickAt(pages, texel, levelSize, atlasTexel, scale);
}

// The atlas texture coordinates of the drawn level's texture coordinates uvw (z unchanged: bricks hold every height).
bool atlasCoordinates(highp sampler3D atlas, highp sampler2D pages, vec3 uvw, vec2 levelSize, out vec3 atlasUvw) {
    vec2 atlasTexel;
    bool present = atlasTexelOf(pages, uvw.xy * levelSize, levelSize, atlasTexel);
    atlasUvw = vec3(atlasTexel / vec2(textureSize(atlas, 0).xy), uvw.z);
    return present;
}

// The hardware-filtered value at the drawn level's texture coordinates uvw, brickMissing() where no brick on the GPU
// draws it.
float brickTexture(highp sampler3D atlas, highp sampler2D pages, vec3 uvw, vec2 levelSize) {
    vec3 atlasUvw;
    return atlasCoordinates(atlas, pages, uvw, levelSize, atlasUvw) ? texture(atlas, atlasUvw).r : brickMissing();
}
