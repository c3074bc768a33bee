declare module "plotly.js-basic-dist-min" {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  const Plotly: any;
  export default Plotly;
}

interface Window {
  __impulso?: Record<string, unknown>;
}

// images Vite bundles: the import is the asset's URL (same origin, hashed name)
declare module "*.jpg" {
  const url: string;
  export default url;
}
