// @ts-check
// The views the volume benchmarks render the sample typhoon from (Hato at 2017-08-23T00:00Z, 46 m/s, 114.5° E
// 21.5° N, six hours before landfall).
export const VOLUME_VIEWS = [
  { name: "top", camera: { longitude: 114.5, latitude: 21.5, height: 900_000, pitch: -90 } },
  { name: "oblique", camera: { longitude: 114.5, latitude: 17.0, height: 800_000, pitch: -45 } },
  // From 250 km south of the eye at 100 km (drawn heights are ×30), looking north through the eyewall.
  { name: "grazing", camera: { longitude: 114.5, latitude: 19.2, height: 100_000, pitch: -8 } },
];
