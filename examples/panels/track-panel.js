// The storm track panel: the tile set's track (`typhoon-tiles build --track`, the manifest's `track`) drawn as
// entities by CesiumTyphoon.addStormTrack (the path, a point per step coloured by intensity, the centre now), shown
// or hidden, and the field's blending in time along it (`field.timeBlending`). A tile set without a track hides the
// section.
/* global CesiumTyphoon */

/**
 * @param {any} viewer
 * @param {any} field
 * @returns {import("./controls.js").Control[]}
 */
export function trackControls(viewer, field) {
  const section = document.getElementById("track-section");
  if (field.manifest.track === undefined) {
    section.hidden = true;
    return [];
  }
  const track = CesiumTyphoon.addStormTrack(viewer.entities, field);
  window.stormTrack = track;
  const entities = [track.path, ...track.steps, track.now];
  return [
    {
      id: "track-show",
      param: "track",
      read: () => String(track.path.show),
      apply: (value) => {
        for (const entity of entities) entity.show = value === "true";
      },
    },
    {
      id: "track-motion",
      param: "blend",
      read: () => String(field.timeBlending === "motion"),
      apply: (value) => (field.timeBlending = value === "true" ? "motion" : "linear"),
    },
  ];
}
