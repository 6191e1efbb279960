// The fusion panel: volume.fusion (particles and volume occlude each other, paper §3.3) and volume.fusionLambda
// (λ of Eq. 12), both set at run time.

/**
 * @param {{ volume: any }} layers
 * @returns {import("./controls.js").Control[]}
 */
export function fusionControls(layers) {
  return [
    {
      id: "fusion",
      param: "fusion",
      read: () => String(layers.volume.fusion),
      apply: (value) => (layers.volume.fusion = value === "true"),
    },
    {
      id: "fusion-lambda",
      param: "lambda",
      read: () => String(layers.volume.fusionLambda),
      apply: (value) => (layers.volume.fusionLambda = Number(value)),
      format: (value) => Number(value).toFixed(2),
      enabled: () => layers.volume.fusion,
    },
  ];
}
