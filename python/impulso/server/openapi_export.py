"""Write or check the committed OpenAPI schema: `python -m impulso.server.openapi_export [--check] schema`.

The schema is generated from the FastAPI app (and so from impulso.Scenario); the web app's API
types are generated from it in turn (web/src/api/types.gen.ts). `--check` fails when
regenerating would change the committed file.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

FILENAME = "openapi.json"


def render() -> str:
    from impulso.server.app import close, create_app

    with tempfile.TemporaryDirectory() as tmp:
        app = create_app(tmp, static_dir=tmp, warm_up=False)
        schema = app.openapi()
        close(app, wait=False)
    schema["info"]["version"] = "0"  # the package version would churn the file at every release
    return json.dumps(schema, indent=2, sort_keys=False, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m impulso.server.openapi_export")
    p.add_argument("--check", action="store_true", help="fail if the committed file is out of date")
    p.add_argument("directory", nargs="?", default="schema")
    args = p.parse_args(argv)
    target = Path(args.directory) / FILENAME
    text = render()
    if args.check:
        current = target.read_text() if target.is_file() else ""
        if current != text:
            print(
                f"{target} is out of date: run `python -m impulso.server.openapi_export {args.directory}`",
                file=sys.stderr,
            )
            return 1
        print(f"{target} is up to date")
        return 0
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text)
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
