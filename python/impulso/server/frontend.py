"""Building the web app's static files from `web/` when they are missing (a source checkout)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from impulso.server.app import STATIC_DIR

WEB_DIR = Path(__file__).resolve().parents[3] / "web"


def is_built(static_dir: Path = STATIC_DIR) -> bool:
    return (static_dir / "index.html").is_file()


def build(web_dir: Path = WEB_DIR, *, quiet: bool = False) -> bool:
    """Run `npm ci` (when node_modules is missing) and `npm run build` in web/. Returns whether the
    static files exist afterwards; says why not when they do not."""
    if not (web_dir / "package.json").is_file():
        print(f"impulso: no web/ sources at {web_dir}; serving the API only")
        return False
    npm = shutil.which("npm")
    if npm is None:
        print(
            "impulso: the web app is not built and npm is not installed (Node.js 20+); serving the API only"
        )
        return False
    out = subprocess.DEVNULL if quiet else None
    try:
        if not (web_dir / "node_modules").is_dir():
            print("impulso: installing the web app's packages (npm ci) ...", flush=True)
            subprocess.run(
                [npm, "ci", "--no-audit", "--no-fund"], cwd=web_dir, check=True, stdout=out
            )
        print("impulso: building the web app (npm run build) ...", flush=True)
        subprocess.run([npm, "run", "build"], cwd=web_dir, check=True, stdout=out)
    except subprocess.CalledProcessError as exc:
        print(f"impulso: building the web app failed ({exc}); serving the API only")
        return False
    return is_built()
