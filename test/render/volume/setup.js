// Browser side of the volume's golden cases: loads the case's tile set, adds a
// TyphoonVolumePrimitive with the case's options and renders until its first
// textures are on the GPU. A case's scene.json passes
// { manifest, volume: { ...options }, change?: { frame, volume: { ...options } } }.

/** Renders until the field hands out textures for the clock's time (tiles stream in over frames). */
export async function waitForVolume(viewer, field, variable) {
  for (let frame = 0; frame < 300; frame++) {
    viewer.render();
    const textures = field.getVolumeTextures(viewer.scene.frameState, variable, viewer.clock.currentTime);
    if (textures !== undefined) return textures;
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
  throw new Error("the volume's textures did not arrive within 300 frames");
}

export async function setup(viewer, CesiumTyphoon, options) {
  const field = await CesiumTyphoon.TyphoonField.fromUrl(options.manifest);
  field.errorEvent.addEventListener((error) => console.error(error.message));
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...options.volume }));
  window.volume = volume;
  await waitForVolume(viewer, field, volume.variable);
  return {
    beforeFrame(frame) {
      if (options.change && frame === options.change.frame) Object.assign(volume, options.change.volume);
    },
  };
}
