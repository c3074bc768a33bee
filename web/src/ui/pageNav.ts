// The links between the pages (Run, Campaign) in the top bar. A page is mounted once per load
// (main.ts), so going to another page loads it; the Campaign link from the Run page carries the
// Run page's scenario (#/campaign?s=packed), the campaign's base by default.

import { pack } from "../model/packed";
import type { Page } from "../pages/page";
import { h } from "./dom";

const LINKS = [
  { route: "run", key: "navRun" },
  { route: "campaign", key: "navCampaign" },
] as const;

export function pageNav(current: string, page: Page): HTMLElement {
  const links = LINKS.map(({ route, key }) => {
    const a = h("a", { href: `#/${route}`, i18n: key, "aria-current": route === current ? "page" : undefined });
    if (route === "campaign" && current === "run") {
      a.addEventListener("click", (e) => {
        e.preventDefault();
        void withScenario(page).then((hash) => (location.hash = hash));
      });
    }
    return a;
  });
  // the hash names another page: load it (a link, the Back button, a sample opened as a run)
  window.addEventListener("hashchange", () => {
    const next = /^#\/?([\w-]+)/.exec(location.hash)?.[1] ?? "run";
    if (next !== current && LINKS.some((l) => l.route === next)) location.reload();
  });
  return h("nav", { class: "page-nav", "data-i18n-label": "pagesNav" }, ...links);
}

async function withScenario(page: Page): Promise<string> {
  try {
    const scenario = (page.probe().scenario as (() => unknown) | undefined)?.();
    return scenario ? `#/campaign?s=${await pack(scenario)}` : "#/campaign";
  } catch {
    return "#/campaign"; // a form that does not build: the campaign page offers the presets
  }
}
