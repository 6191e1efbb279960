// Shell geometry: a lat/lon/height box on the ellipsoid (float32 twin of
// lib/volume/shellGeometry.ts). Gives the first stretch of a ray inside the box
// and converts points to geodetic coordinates.
//
// Expects, defined before it (injected from TypeScript):
//   ELLIPSOID_A, ELLIPSOID_B   semi-axes, metres
//   ELLIPSOID_E2, ELLIPSOID_EP2  first and second eccentricity squared
// Box arguments: lonLat = (west, south, east, north) radians (east may exceed pi),
// heights = (minimum, maximum) drawn heights in metres.

const float SHELL_TWO_PI = 6.283185307179586;
const int SHELL_MAX_ROOTS = 11;

// ECEF -> (longitude, latitude, height): Bowring's one-step formula.
vec3 shellGeodetic(vec3 p) {
    float rho = length(p.xy);
    float theta = atan(p.z * ELLIPSOID_A, rho * ELLIPSOID_B);
    float st = sin(theta);
    float ct = cos(theta);
    float latitude = atan(p.z + ELLIPSOID_EP2 * ELLIPSOID_B * st * st * st, rho - ELLIPSOID_E2 * ELLIPSOID_A * ct * ct * ct);
    float sl = sin(latitude);
    float height = rho * cos(latitude) + p.z * sl - ELLIPSOID_A * sqrt(1.0 - ELLIPSOID_E2 * sl * sl);
    return vec3(atan(p.y, p.x), latitude, height);
}

// Longitude offset from west, wrapped into [-gap/2, span + gap/2) where gap = 2pi - span:
// the one place the antimeridian is handled. Points just west of the west edge get small
// negative offsets (not nearly 2pi), so a float32 rounding at the edge cannot jump a whole turn.
float shellLongitudeOffset(float longitude, float west, float span) {
    float halfGap = 0.5 * (SHELL_TWO_PI - span);
    return mod(longitude - west + halfGap, SHELL_TWO_PI) - halfGap;
}

bool shellContains(vec3 geodetic, vec4 lonLat, vec2 heights) {
    float offset = shellLongitudeOffset(geodetic.x, lonLat.x, lonLat.z - lonLat.x);
    return offset >= 0.0 && offset <= lonLat.z - lonLat.x
        && geodetic.y >= lonLat.y && geodetic.y <= lonLat.w
        && geodetic.z >= heights.x && geodetic.z <= heights.y;
}

void shellPushRoot(float t, inout float roots[SHELL_MAX_ROOTS], inout int count) {
    if (t > 0.0 && count < SHELL_MAX_ROOTS) {
        roots[count] = t;
        count++;
    }
}

// Real roots of a t^2 + b t + c = 0 in the stable form.
void shellPushQuadratic(float a, float b, float c, inout float roots[SHELL_MAX_ROOTS], inout int count) {
    if (abs(a) < 1.0e-30) {
        if (abs(b) > 1.0e-30) shellPushRoot(-c / b, roots, count);
        return;
    }
    float disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return;
    float q = -0.5 * (b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    shellPushRoot(q / a, roots, count);
    if (q != 0.0) shellPushRoot(c / q, roots, count);
}

// The ellipsoid with radii (a + h, a + h, b + h); coordinates scaled to it so the terms stay near 1.
void shellEllipsoidRoots(vec3 origin, vec3 direction, float height, inout float roots[SHELL_MAX_ROOTS], inout int count) {
    vec3 radii = vec3(ELLIPSOID_A + height, ELLIPSOID_A + height, ELLIPSOID_B + height);
    vec3 o = origin / radii;
    vec3 d = direction / radii;
    shellPushQuadratic(dot(d, d), 2.0 * dot(o, d), dot(o, o) - 1.0, roots, count);
}

// The first positive hit of the ellipsoid at drawn height `height`, or -1.
float shellEllipsoidFirstHit(vec3 origin, vec3 direction, float height) {
    float roots[SHELL_MAX_ROOTS];
    int count = 0;
    shellEllipsoidRoots(origin, direction, height, roots, count);
    float t = -1.0;
    for (int i = 0; i < count; i++) {
        if (t < 0.0 || roots[i] < t) t = roots[i];
    }
    return t;
}

void shellMeridianRoot(vec3 origin, vec3 direction, float longitude, inout float roots[SHELL_MAX_ROOTS], inout int count) {
    vec2 n = vec2(-sin(longitude), cos(longitude));
    float denom = dot(n, direction.xy);
    if (abs(denom) > 1.0e-30) shellPushRoot(-dot(n, origin.xy) / denom, roots, count);
}

// The cone of geodetic latitude phi: (z + e2 N sin phi)^2 cos^2 phi = (x^2 + y^2) sin^2 phi.
void shellLatitudeRoots(vec3 origin, vec3 direction, float latitude, inout float roots[SHELL_MAX_ROOTS], inout int count) {
    float sl = sin(latitude);
    float cl = cos(latitude);
    float k = ELLIPSOID_E2 * ELLIPSOID_A * sl / sqrt(1.0 - ELLIPSOID_E2 * sl * sl);
    // Metres scaled by 1/a keep the squares in a comfortable float range.
    vec3 o = vec3(origin.xy, origin.z + k) / ELLIPSOID_A;
    vec3 d = direction / ELLIPSOID_A;
    float c2 = cl * cl;
    float s2 = sl * sl;
    shellPushQuadratic(
        d.z * d.z * c2 - dot(d.xy, d.xy) * s2,
        2.0 * (o.z * d.z * c2 - dot(o.xy, d.xy) * s2),
        o.z * o.z * c2 - dot(o.xy, o.xy) * s2,
        roots, count);
}

// First stretch [tEnter, tExit] of the ray (t >= 0) inside the box; false when it misses.
// Breakpoints are every boundary crossing; the first segment whose midpoint is inside
// starts the stretch, and following inside segments extend it.
bool shellInterval(vec3 origin, vec3 direction, vec4 lonLat, vec2 heights, out vec2 interval) {
    float roots[SHELL_MAX_ROOTS];
    int count = 0;
    shellPushRoot(1.0e-30, roots, count);
    shellEllipsoidRoots(origin, direction, heights.y, roots, count);
    shellEllipsoidRoots(origin, direction, heights.x, roots, count);
    if (lonLat.z - lonLat.x < SHELL_TWO_PI - 1.0e-6) {
        shellMeridianRoot(origin, direction, lonLat.x, roots, count);
        shellMeridianRoot(origin, direction, lonLat.z, roots, count);
    }
    shellLatitudeRoots(origin, direction, lonLat.y, roots, count);
    shellLatitudeRoots(origin, direction, lonLat.w, roots, count);
    // Insertion sort: at most 11 values.
    for (int i = 1; i < SHELL_MAX_ROOTS; i++) {
        if (i >= count) break;
        float key = roots[i];
        int j = i - 1;
        while (j >= 0 && roots[j] > key) {
            roots[j + 1] = roots[j];
            j--;
        }
        roots[j + 1] = key;
    }
    float enter = -1.0;
    for (int i = 0; i + 1 < SHELL_MAX_ROOTS; i++) {
        if (i + 1 >= count) break;
        float t0 = roots[i];
        float t1 = roots[i + 1];
        if (t1 - t0 <= 0.0) continue;
        bool inside = shellContains(shellGeodetic(origin + 0.5 * (t0 + t1) * direction), lonLat, heights);
        if (inside && enter < 0.0) enter = t0;
        if (!inside && enter >= 0.0) {
            interval = vec2(enter, t0);
            return true;
        }
        if (inside && i + 2 == count) {
            interval = vec2(enter, t1);
            return true;
        }
    }
    interval = vec2(0.0);
    return false;
}
