// impulso's web app: a thin shell. It draws the top bar, picks the page from the URL's hash and
// mounts it; every panel lives in its own module (web/src/pages/, web/src/ui/) and the panels of
// a page talk through that page's store.

import "./style.css";
import { apply, lang } from "./i18n";
import type { Page } from "./pages/page";
import { CampaignPage } from "./pages/campaign/page";
import { RunPage } from "./pages/run/page";
import { h } from "./ui/dom";
import { languageSelect } from "./ui/languageSelect";
import { pageNav } from "./ui/pageNav";
import { preparePrint } from "./ui/print";

/** the pages by the first part of the hash (#/run...); a new page is one more line */
const PAGES: Record<string, () => Page> = {
  run: () => new RunPage(),
  campaign: () => new CampaignPage(),
};

function route(): string {
  const name = /^#\/?([\w-]+)/.exec(location.hash)?.[1] ?? "run";
  return name in PAGES ? name : "run";
}

async function main(root: HTMLElement): Promise<void> {
  const page = PAGES[route()]();
  const skip = h("a", { class: "skip-link", href: "#simulate", i18n: "skipToSimulate" });
  skip.addEventListener("click", (e) => {
    e.preventDefault();
    page.skipTarget();
  });
  const header = h(
    "header",
    { class: "topbar" },
    h("div", { class: "brand" }, h("h1", {}, "impulso"), h("span", { class: "subtitle", i18n: "appSubtitle" }), pageNav(route(), page)),
    h("div", { class: "tools" }, page.tools, languageSelect()),
  );
  root.append(skip, header, page.el);
  document.documentElement.lang = lang();
  apply(document.body);
  window.__impulso = page.probe();
  preparePrint();
  if (await page.start()) document.body.dataset.ready = "true";
}

void main(document.getElementById("app")!);
