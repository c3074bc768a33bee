// Printing: the plots redrawn for a column of the paper, and the 3D view as a picture (a WebGL
// canvas resized for print is cleared before it can be drawn again). Print lays the page out at
// the paper's width, which the page cannot measure beforehand: the plots take a width that fits
// half of A4 or Letter (190 mm or more of text width).

import { plotlyNow } from "../plots/plots";

const PRINT_WIDTH = 340; // CSS px: half of A4's 718 px text width, less the gap
const PRINT_HEIGHT = 210;

export function preparePrint(): void {
  const media = window.matchMedia("print");
  const toPaper = () => {
    // before the resize observers clear the canvases: keep what they show
    document.querySelectorAll<HTMLCanvasElement>(".view3d canvas").forEach((canvas) => {
      const host = canvas.parentElement!;
      let img = host.querySelector<HTMLImageElement>("img.print-snapshot");
      if (!img) {
        img = document.createElement("img");
        img.className = "print-snapshot";
        img.alt = "";
        host.append(img);
      }
      try {
        img.src = canvas.toDataURL("image/png");
      } catch {
        /* a tainted or lost context: print without it */
      }
    });
    sizePlots(true);
  };
  media.addEventListener("change", (e) => (e.matches ? toPaper() : sizePlots(false)));
  window.addEventListener("beforeprint", toPaper);
  window.addEventListener("afterprint", () => sizePlots(false));
}

let onPaper = false;

function sizePlots(paper: boolean): void {
  const P = plotlyNow();
  if (!P || onPaper === paper) return;
  onPaper = paper;
  document.querySelectorAll<HTMLElement>(".js-plotly-plot").forEach((el) => {
    void P.relayout(el, paper ? { width: PRINT_WIDTH, height: PRINT_HEIGHT } : { width: null, height: 260, autosize: true });
  });
}
