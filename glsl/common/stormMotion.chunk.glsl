// Motion-compensated blending in time (docs/field.md, "Blending in time"): where a point reads each of the two
// time steps so that both steps' storms land where the storm is at the time weight f. The GPU side of
// lib/field/stormMotion.ts, which documents the method; the caller's units (degrees, or a level texture's
// coordinates) are the uniforms' units.
//
// Expects nothing defined before it. Only included with STORM_MOTION defined (a pair with a track).

// (centre x, centre y at the earlier step, move x, move y to the later step's centre).
uniform vec4 u_stormMotion;
// (km per unit x, km per unit y, units of x in a turn of longitude, unused).
uniform vec4 u_stormMotionMetric;
// (full shift within, no shift beyond), km from the centre at f.
uniform vec2 u_stormMotionRadiiKm;

// g: 1 near the storm, 0 far from it, smoothstep between.
float stormMotionWeight(vec2 p, float f) {
    vec2 d = p - (u_stormMotion.xy + f * u_stormMotion.zw);
    d.x -= u_stormMotionMetric.z * floor(d.x / u_stormMotionMetric.z + 0.5);
    float distanceKm = length(d * u_stormMotionMetric.xy);
    return 1.0 - smoothstep(u_stormMotionRadiiKm.x, u_stormMotionRadiiKm.y, distanceKm);
}

// Where p reads the earlier step (xy) and the later (zw) at time weight f.
vec4 stormMotionPositions(vec2 p, float f) {
    vec2 shift = stormMotionWeight(p, f) * u_stormMotion.zw;
    return vec4(p - f * shift, p + (1.0 - f) * shift);
}
