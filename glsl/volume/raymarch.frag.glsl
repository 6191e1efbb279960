// Ray-march pass: one ray per pixel from the camera through the shell segment of
// the typhoon domain, sampled in the chosen interpolation mode, classified by the
// transfer function and composited front to back (Eq. 2-3, with the corrected
// alpha'_{i+1} = alpha'_i + (1 - alpha'_i) alpha_i). Stops at the globe (its depth
// texture, else the ellipsoid). In 2D and Columbus view the same march runs through the box of map coordinates
// (docs/scene-modes.md): only where a ray enters and leaves, and how a point becomes longitude, latitude and height,
// change; opacity is per metre, each step's map length taken back to metres on the ground (the projection's local
// scale), so the map shows the opacity the globe does. Writes premultiplied RGBA at every pixel (zero off the volume,
// so the offscreen target of the edge pass needs no clear).
// Fused (FUSION), each ray also stops at the scene's depth (opaque primitives), covers only this frustum's slab,
// and composites the nearest particle in where it reaches it (Eq. 12), at every pixel, since this pass is then
// what puts the particles on screen. With FUSION_EDGES it also writes the volume's own opacity to attachment 1,
// for the edge pass to find edges of the volume and not of the particles.
//
// Expects, defined before it (from lib/volume/volumeShaders.ts):
//   INTERPOLATION_NEAREST/TRILINEAR/TRILINEAR_MANUAL/HYBRID (codes), INTERPOLATION (one of them)
//   HEIGHT_TABLE_SIZE, TRANSFER_FUNCTION_SIZE, ELLIPSOID_* (see shell.chunk.glsl)
//   optional SILHOUETTE, FUSION, FUSION_EDGES; LOG_DEPTH_READ_ONLY with log depth
// and, in this order, the chunks glsl/common/shell.chunk.glsl, glsl/volume/sampling.chunk.glsl and with FUSION
// glsl/common/depthPacking.chunk.glsl and glsl/fusion/fusion.chunk.glsl.

uniform sampler2D u_table;
// (minimum value, 1 / (maximum - minimum)).
uniform vec2 u_valueRange;
// Drawn box: (west, south, east, north) radians and (minimum, maximum) drawn heights, metres.
uniform vec4 u_box;
uniform vec2 u_boxHeights;
// Data box: (west, south, longitude span, latitude span) radians.
uniform vec4 u_data;
// (height scale, height offset m, first level's height m, 1 / (last - first level height)).
uniform vec4 u_heightMap;
uniform vec4 u_heightTable[HEIGHT_TABLE_SIZE / 4];
// (step voxels, early termination alpha, hybrid spacing, jitter 0/1).
uniform vec4 u_march;
// 1 / the opacity length (metres): the table's opacity is that of one opacity length of path.
uniform float u_inverseOpacityLength;
uniform float u_maximumSamples;
// (strength, exponent).
uniform vec2 u_silhouette;
// 2D and Columbus view: the map's projection (1 for Web Mercator else 0, semi-major axis m) and the drawn box in map
// coordinates (height, easting, northing; easting unwrapped past the map's edge for a box across the antimeridian).
uniform vec2 u_mapProjection;
uniform vec3 u_mapBoxMinimum;
uniform vec3 u_mapBoxMaximum;

// On the map (2D, Columbus view) the world is Cesium's map coordinates and the box is an axis-aligned box of them;
// in 3D it is the ellipsoidal shell. (Morphs do not draw the volume.)
bool onMap() {
    return czm_sceneMode != czm_sceneMode3D;
}

// Map coordinates -> (longitude, latitude, height): the projection's inverse.
vec3 mapGeodetic(vec3 p) {
    float a = u_mapProjection.y;
    float latitude = u_mapProjection.x > 0.5 ? 2.0 * atan(exp(p.z / a)) - 0.5 * czm_pi : p.z / a;
    return vec3(p.y / a, latitude, p.x);
}

vec3 worldGeodetic(vec3 p) {
    return onMap() ? mapGeodetic(p) : shellGeodetic(p);
}

// The ray's stretch (t >= 0) inside the box from `minimum` to `maximum` (slabs); false when it misses.
bool boxInterval(vec3 origin, vec3 direction, vec3 minimum, vec3 maximum, out vec2 interval) {
    vec3 inverse = 1.0 / direction;
    vec3 t0 = (minimum - origin) * inverse;
    vec3 t1 = (maximum - origin) * inverse;
    vec3 near = min(t0, t1);
    vec3 far = max(t0, t1);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float exit = min(min(far.x, far.y), far.z);
    interval = vec2(enter, exit);
    return exit > enter;
}

// The ray's stretch inside the map box, cut to the map (eastings within half the map's width): a box past the
// map's edge (across the antimeridian) is drawn as its copy a map's width over, on the other edge, where those
// longitudes lie. In 2D, Cesium draws the edge region once from each side; each sees its part.
bool mapInterval(vec3 origin, vec3 direction, out vec2 interval) {
    float halfWidth = czm_pi * u_mapProjection.y;
    bool hit = false;
    interval = vec2(1.0e30, -1.0e30);
    for (int copy = -1; copy <= 1; copy++) {
        vec3 shift = vec3(0.0, 2.0 * halfWidth * float(copy), 0.0);
        vec3 minimum = u_mapBoxMinimum + shift;
        vec3 maximum = u_mapBoxMaximum + shift;
        minimum.y = max(minimum.y, -halfWidth);
        maximum.y = min(maximum.y, halfWidth);
        vec2 stretch;
        if (maximum.y > minimum.y && boxInterval(origin, direction, minimum, maximum, stretch) && stretch.x < interval.x) {
            interval = stretch;
            hit = true;
        }
    }
    return hit;
}

#ifdef FUSION_EDGES
layout(location = 1) out vec4 out_volumeOpacity;
#endif

#ifdef FUSION
vec4 pendingParticle;
float particleT;
#endif

// Writes the pass's output: what the ray gathered, with a particle it has not reached yet composited behind it.
void finish(vec4 gathered, float volumeOpacity) {
#ifdef FUSION
    if (pendingParticle.a > 0.0) gathered = compositeParticle(gathered, pendingParticle);
#endif
    out_FragColor = gathered;
#ifdef FUSION_EDGES
    out_volumeOpacity = vec4(volumeOpacity);
#endif
}

float heightTableAt(int i) {
    return u_heightTable[i / 4][i - 4 * (i / 4)];
}

// Texture coordinates of a world point: longitude/latitude from the cell edges, height
// through the table (data heights are irregular).
vec3 volumeCoordinates(vec3 positionWC) {
    vec3 geodetic = worldGeodetic(positionWC);
    float u = shellLongitudeOffset(geodetic.x, u_data.x, u_data.z) / u_data.z;
    float v = (geodetic.y - u_data.y) / u_data.w;
    float dataHeightM = (geodetic.z - u_heightMap.y) / u_heightMap.x;
    float x = clamp((dataHeightM - u_heightMap.z) * u_heightMap.w, 0.0, 1.0) * float(HEIGHT_TABLE_SIZE - 1);
    int i = min(HEIGHT_TABLE_SIZE - 2, int(floor(x)));
    float level = mix(heightTableAt(i), heightTableAt(i + 1), x - float(i));
    return vec3(u, v, (level + 0.5) / u_volumeSize.z);
}

float volumeValueAt(vec3 uvw, bool nearest) {
#if INTERPOLATION == INTERPOLATION_TRILINEAR
    return sampleHardware(uvw);
#else
    return nearest ? sampleNearest(uvw) : sampleManual(uvw);
#endif
}

float volumeValue(vec3 positionWC, bool nearest) {
    return volumeValueAt(volumeCoordinates(positionWC), nearest);
}

bool isMissing(float value) {
    // NaN fails every comparison; written so that no compiler folds it away.
    return !(abs(value) < 3.0e38);
}

// Distance along the ray to the globe: its depth texture where the globe is in this
// frustum, and the ellipsoid (drawn height of data height 0; on the map, that height's plane) as the fallback.
float globeDistance(vec3 originWC, vec3 directionWC, vec3 originEC, vec3 directionEC) {
    float t = onMap()
        ? (directionWC.x < 0.0 ? (u_heightMap.y - originWC.x) / directionWC.x : -1.0)
        : shellEllipsoidFirstHit(originWC, directionWC, u_heightMap.y);
    if (t < 0.0) t = 1.0e30;
    vec2 screen = (gl_FragCoord.xy - czm_viewport.xy) / czm_viewport.zw;
    float depth = czm_unpackDepth(texture(czm_globeDepthTexture, screen));
    if (depth > 0.0 && depth < 1.0) {
        vec4 globeEC = czm_windowToEyeCoordinates(gl_FragCoord.xy, depth);
        globeEC /= globeEC.w;
        t = min(t, dot(globeEC.xyz - originEC, directionEC));
    }
    return t;
}

// Metres on the ground per unit of map coordinates along the ray at positionWC (on the globe it is 1: world units
// are metres). A map metre east is cos(latitude) metres on the ground in both projections, a metre north cos(latitude)
// on Web Mercator and 1 on the geographic projection, a metre up a drawn metre.
float mapMetresPerUnit(vec3 positionWC, vec3 directionWC) {
    float cosLatitude = cos(mapGeodetic(positionWC).y);
    float north = u_mapProjection.x > 0.5 ? cosLatitude : 1.0;
    return length(vec3(directionWC.x, directionWC.y * cosLatitude, directionWC.z * north));
}

// A sample's colour and opacity for a step of `lengths` opacity lengths.
vec4 classify(float value, float lengths) {
    float x = clamp((value - u_valueRange.x) * u_valueRange.y, 0.0, 1.0);
    float size = float(TRANSFER_FUNCTION_SIZE);
    vec4 tf = texture(u_table, vec2((x * (size - 1.0) + 0.5) / size, 0.5));
    // The table's opacity is for one opacity length; a step of `lengths` of them lets through (1 - a)^lengths.
    float alpha = 1.0 - pow(max(1.0 - tf.a, 0.0), lengths);
    return vec4(tf.rgb, alpha);
}

#ifdef SILHOUETTE
// Darkens and thickens samples whose gradient lies across the ray (Ebert-Rheingans style).
vec4 silhouette(vec4 sampleColor, vec3 positionWC, vec3 directionWC, float epsilonM) {
    vec3 g = vec3(
        sampleHardware(volumeCoordinates(positionWC + vec3(epsilonM, 0.0, 0.0))) - sampleHardware(volumeCoordinates(positionWC - vec3(epsilonM, 0.0, 0.0))),
        sampleHardware(volumeCoordinates(positionWC + vec3(0.0, epsilonM, 0.0))) - sampleHardware(volumeCoordinates(positionWC - vec3(0.0, epsilonM, 0.0))),
        sampleHardware(volumeCoordinates(positionWC + vec3(0.0, 0.0, epsilonM))) - sampleHardware(volumeCoordinates(positionWC - vec3(0.0, 0.0, epsilonM))));
    float len = length(g);
    if (!(len > 0.0)) return sampleColor;
    float s = pow(1.0 - abs(dot(g / len, directionWC)), u_silhouette.y) * u_silhouette.x;
    return vec4(sampleColor.rgb * (1.0 - s), min(1.0, sampleColor.a * (1.0 + 4.0 * s)));
}
#endif

// What the ray has gathered so far (premultiplied, front to back) and the volume's own share of its opacity.
vec4 gathered = vec4(0.0);
float volumeOpacity = 0.0;

// Composites the volume over [tEnter, tExit] of the ray behind what is gathered. Samples follow the segment's
// length in voxels of the level shown; each sample's opacity, its step's length in metres.
void march(vec3 originWC, vec3 directionWC, float tEnter, float tExit) {
    vec3 a = volumeCoordinates(originWC + tEnter * directionWC) * u_volumeSize;
    vec3 b = volumeCoordinates(originWC + tExit * directionWC) * u_volumeSize;
    float voxels = length(b - a);
    int count = int(clamp(ceil(voxels / u_march.x), 1.0, u_maximumSamples));
    float dt = (tExit - tEnter) / float(count);
    float stepUnits = dt * u_inverseOpacityLength;
    bool map = onMap();
    // Interleaved gradient noise: a per-pixel offset in [0, 1) of a step.
    float offset = u_march.w > 0.5 ? fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))) : 0.5;

    int spacing = int(u_march.z);
    float anchorT0 = 0.0;
    float anchorV0 = 0.0;
    float anchorT1 = 0.0;
    float anchorV1 = 0.0;
#ifdef EMPTY_SPACE
    ivec3 cell0 = ivec3(-1);
    ivec3 cell1 = ivec3(-1);
    bool empty = false;
    int previous = -1;
    vec3 last0 = vec3(0.0);
    vec3 last1 = vec3(0.0);
    vec3 cellTexels0 = CELL_TEXELS;
    vec3 cellTexels1 = CELL_TEXELS;
#endif
    for (int i = 0; i < count; i++) {
        float t = tEnter + (float(i) + offset) * dt;
        vec3 positionWC = originWC + t * directionWC;
#if INTERPOLATION != INTERPOLATION_HYBRID
        vec3 uvw = volumeCoordinates(positionWC);
#endif
#ifdef EMPTY_SPACE
        // A sample in cells with no value that has opacity adds nothing, and so does one in a page with no brick on
        // the GPU (either step: it reads missing data); so do the samples after it that stay in those cells or
        // pages, judged by the texel-space speed since the last sample checked, less one for the path's curvature:
        // they are passed over unread.
        vec3 uvw0;
        vec3 uvw1;
        stepCoordinates(uvw, uvw0, uvw1);
        vec3 here0 = uvw0 * u_volumeSize;
        vec3 here1 = uvw1 * u_volumeSize;
        ivec3 c0;
        ivec3 c1;
        bool present0 = rangeCellOf(u_pages0, here0, c0, cellTexels0);
        bool present1 = rangeCellOf(u_pages1, here1, c1, cellTexels1);
        if (c0 != cell0 || c1 != cell1) {
            cell0 = c0;
            cell1 = c1;
            empty = !present0 || !present1 || !cellsMayBeOpaque(c0, c1, u_valueRange);
        }
        int ahead = 0;
        if (empty && previous >= 0) {
            float gap = float(i - previous);
            float inCell = min(
                samplesInCell(here0, (here0 - last0) / gap, cellTexels0),
                samplesInCell(here1, (here1 - last1) / gap, cellTexels1));
            ahead = int(floor(min(inCell, float(count)))) - 1;
        }
        last0 = here0;
        last1 = here1;
        previous = i;
        if (empty) {
            i += max(ahead, 0);
            continue;
        }
#endif
#if INTERPOLATION == INTERPOLATION_HYBRID
        // Eq. 9: trilinear at every s-th sample and at the exit, linear in between.
        if (i - spacing * (i / spacing) == 0) {
            // The previous anchor's far end is this sample: carry it, so each anchor costs one trilinear read.
            anchorV0 = i == 0 ? volumeValue(positionWC, false) : anchorV1;
            anchorT0 = t;
            anchorT1 = i + spacing < count ? tEnter + (float(i + spacing) + offset) * dt : tExit;
            anchorV1 = volumeValue(originWC + anchorT1 * directionWC, false);
        }
        float span = anchorT1 - anchorT0;
        float value = span > 0.0 ? anchorV0 + (anchorV1 - anchorV0) * (t - anchorT0) / span : anchorV0;
#elif INTERPOLATION == INTERPOLATION_NEAREST
        float value = volumeValueAt(uvw, true);
#else
        float value = volumeValueAt(uvw, false);
#endif
        if (isMissing(value)) continue;
        vec4 sampleColor = classify(value, map ? stepUnits * mapMetresPerUnit(positionWC, directionWC) : stepUnits);
#ifdef SILHOUETTE
        sampleColor = silhouette(sampleColor, positionWC, directionWC, dt);
#endif
        float weight = (1.0 - gathered.a) * sampleColor.a;
        gathered += vec4(sampleColor.rgb * weight, weight);
        volumeOpacity += (1.0 - volumeOpacity) * sampleColor.a;
        if (gathered.a >= u_march.y) break;
    }
}

void main() {
    vec4 nearEC = czm_windowToEyeCoordinates(vec4(gl_FragCoord.xy, 0.0, 1.0));
    nearEC /= nearEC.w;
    // 2D's camera is orthographic, as is a 3D camera with an orthographic frustum: parallel rays, straight down in 2D.
    bool orthographic = czm_orthographicIn3D == 1.0 || czm_sceneMode == czm_sceneMode2D;
    vec3 originEC = orthographic ? vec3(nearEC.xy, 0.0) : vec3(0.0);
    vec3 directionEC = orthographic ? vec3(0.0, 0.0, -1.0) : normalize(nearEC.xyz);
    vec3 originWC = (czm_inverseView * vec4(originEC, 1.0)).xyz;
    vec3 directionWC = normalize(czm_inverseViewRotation * directionEC);

#ifdef FUSION
    pendingParticle = particleColor();
    particleT = particleDistance(originEC, directionEC);
#endif
    vec2 interval;
    bool hit = onMap()
        ? mapInterval(originWC, directionWC, interval)
        : shellInterval(originWC, directionWC, u_box, u_boxHeights, interval);
    if (!hit) {
        finish(vec4(0.0), 0.0);
        return;
    }
    float tEnter = interval.x;
    float tExit = min(interval.y, globeDistance(originWC, directionWC, originEC, directionEC));
#ifdef FUSION
    vec2 slab = frustumInterval(originEC, directionEC);
    tEnter = max(tEnter, slab.x);
    tExit = min(min(tExit, slab.y), sceneDistance(originEC, directionEC));
#endif
    if (!(tExit > tEnter)) {
        finish(vec4(0.0), 0.0);
        return;
    }

#ifdef FUSION
    // A particle inside [tEnter, tExit] splits the ray: march up to it, composite it, march on behind it.
    if (pendingParticle.a > 0.0 && particleT > tEnter && particleT < tExit) {
        march(originWC, directionWC, tEnter, particleT);
        gathered = compositeParticle(gathered, pendingParticle);
        pendingParticle = vec4(0.0);
        if (gathered.a < u_march.y) march(originWC, directionWC, particleT, tExit);
        finish(gathered, volumeOpacity);
        return;
    }
    // In front of the volume it goes first; behind it, finish() puts it last.
    if (pendingParticle.a > 0.0 && particleT <= tEnter) {
        gathered = compositeParticle(gathered, pendingParticle);
        pendingParticle = vec4(0.0);
    }
#endif
    if (gathered.a < u_march.y) march(originWC, directionWC, tEnter, tExit);
    finish(gathered, volumeOpacity);
}
