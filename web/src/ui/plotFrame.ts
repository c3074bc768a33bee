// A plot's frame: the plot, and one tools button (one tab stop per plot) that opens PNG, SVG
// and reset axes for the keyboard; the mouse has the same in Plotly's toolbar.

import type { Key } from "../i18n";
import { type PlotHosts, exportPlot, resetAxes } from "../plots/plots";
import { h } from "./dom";

/** `title`: the plot's title key, for the tools button's name ("Plot tools Orbital speed") */
export function plotFrame(host: HTMLElement, title: Key): HTMLElement {
  const names = h(
    "span",
    { hidden: true },
    h("span", { id: `${host.id}-tools-word`, i18n: "plotTools" }),
    h("span", { id: `${host.id}-tools-title`, i18n: title }),
  );
  const menu = h(
    "div",
    { class: "plot-menu", hidden: true },
    h("button", { type: "button", class: "secondary", "data-i18n": "downloadPng", onclick: () => void exportPlot(host, "png").finally(close) }),
    h("button", { type: "button", class: "secondary", "data-i18n": "downloadSvg", onclick: () => void exportPlot(host, "svg").finally(close) }),
    h("button", { type: "button", class: "secondary", "data-i18n": "resetAxes", onclick: () => void resetAxes(host).finally(close) }),
  );
  const toggle = h("button", {
    type: "button",
    class: "icon plot-tools",
    "aria-expanded": "false",
    "aria-controls": `${host.id}-menu`,
    "aria-labelledby": `${host.id}-tools-word ${host.id}-tools-title`,
  }, "⋯");
  menu.id = `${host.id}-menu`;
  function close(): void {
    menu.hidden = true;
    toggle.setAttribute("aria-expanded", "false");
  }
  toggle.addEventListener("click", () => {
    const open = menu.hidden;
    menu.hidden = !open;
    toggle.setAttribute("aria-expanded", String(open));
    if (open) (menu.firstElementChild as HTMLElement | null)?.focus();
  });
  menu.addEventListener("keydown", (e) => {
    if (e.key === "Escape") {
      close();
      toggle.focus();
    }
  });
  return h("figure", { class: "plot-frame" }, host, h("div", { class: "plot-toolbar" }, names, toggle, menu));
}

/** the five plots of a run, with ids `${prefix}-speed` ... */
export function runPlotHosts(prefix: string): PlotHosts {
  const host = (name: string) => h("div", { class: "plot", id: `${prefix}-${name}` });
  return { speed: host("speed"), radius: host("radius"), angles: host("angles"), rates: host("rates"), thrusters: host("thrusters") };
}

/** the frames of a run's five plots, titled for their tools buttons */
export function runPlotFrames(hosts: PlotHosts): HTMLElement[] {
  return [
    plotFrame(hosts.speed, "plotSpeed"),
    plotFrame(hosts.radius, "plotRadius"),
    plotFrame(hosts.angles, "plotAngles"),
    plotFrame(hosts.rates, "plotRates"),
    plotFrame(hosts.thrusters, "plotThrusters"),
  ];
}
