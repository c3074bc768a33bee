"""/docs and /redoc work offline: every script, style and icon they name is served here."""

from __future__ import annotations

import re

import pytest

URL = re.compile(r"""(?:src|href)\s*=\s*["']([^"']+)["']|url\(\s*["']?([^"')]+)""")


@pytest.mark.parametrize("page", ["/docs", "/redoc"])
def test_docs_name_no_other_server(client, page):
    r = client.get(page)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    html = r.text
    assert "fastapi-offline" not in html, (
        "the docs assets are not installed: pip install 'impulso[server]'"
    )
    # no absolute URL of another server anywhere in the page (scripts, styles, fonts, icons)
    assert not re.search(r"https?://(?!127\.0\.0\.1|localhost)", html), re.findall(
        r"https?://[^\s\"'<>]+", html
    )
    assets = [a or b for a, b in URL.findall(html)]
    assert any(a.endswith(".js") for a in assets), assets
    for asset in assets:
        got = client.get(asset)
        assert got.status_code == 200 and got.content, asset
    assert client.get("/openapi.json").status_code == 200
