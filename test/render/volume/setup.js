// Browser side of the volume's golden cases: loads the case's tile set, adds a
// TyphoonVolumePrimitive with the case's options and renders until its first
// textures are on the GPU. A case's scene.json passes
// { manifest, volume: { ...options }, change?: { frame, volume: { ...options } } }.
import { waitForVolume } from "/test/support/page/viewer.js";

export async function setup(viewer, CesiumTyphoon, options) {
  const field = await CesiumTyphoon.TyphoonField.fromUrl(options.manifest);
  field.errorEvent.addEventListener((error) => console.error(error.message));
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...options.volume }));
  window.volume = volume;
  await waitForVolume(viewer, field, volume.variable);
  return {
    field,
    beforeFrame(frame) {
      if (options.change && frame === options.change.frame) Object.assign(volume, options.change.volume);
    },
  };
}
