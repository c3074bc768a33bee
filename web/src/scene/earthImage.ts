// The Blue Marble (docs/web.md, the orbit view), loaded once for the views that draw it: the
// 3D Earth's texture and the ground track's map share one request.

import earthImage from "./earth-blue-marble-2048.jpg";

let loading: Promise<HTMLImageElement> | null = null;

export function loadEarthImage(): Promise<HTMLImageElement> {
  loading ??= new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => {
      loading = null; // a later view may try again
      reject(new Error("the Earth's image did not load"));
    };
    img.src = earthImage;
  });
  return loading;
}
