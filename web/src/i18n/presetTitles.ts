// The presets' titles (the first comment line of each preset file, in English, as GET
// /api/presets gives them) in the page's language; a preset not listed here shows the server's.

import type { Lang } from "./strings";

const ES: Record<string, string> = {
  thesis: "Ejemplo de la app de la tesis: propulsor 1 durante 0,05 s",
  "thesis-single": "Tesis: un solo propulsor (1, luego 2)",
  "thesis-opposite": "Tesis: pareja opuesta (1+6, luego 2+5)",
  "thesis-collinear": "Tesis: pareja colineal (1+2)",
  "cubesat-1u": "CubeSat 1U, gas frío MEMS de 1 mN, 500 km",
  "cubesat-3u": "CubeSat 3U, gas frío de 10 mN, 500 km",
  "cubesat-6u": "CubeSat 6U, gas frío de 25 mN, 500 km",
  "cubesat-3u-control": "CubeSat 3U, control en lazo cerrado",
};

export const PRESETS_TRANSLATED = Object.keys(ES);

export function presetTitle(name: string, serverTitle: string, lang: Lang): string {
  return (lang === "es" ? ES[name] : undefined) ?? serverTitle;
}
