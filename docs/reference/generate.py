"""The generated pages of the documentation site (mkdocs.yml's hook, docs/reference/hooks.py).

Each function returns one page's Markdown from the source of truth, so the site cannot drift:
the scenario reference from schema/scenario.schema.json, the command line from the typer app,
the HTTP API from schema/openapi.json (rendered here as text: no viewer from a CDN), a page per
preset from python/impulso/presets/, the benchmarks from benches/README.md. tests/docs/ checks
the scenario page's fields against the schema.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]


def _cell(text: Any) -> str:
    """Table-cell text: one line, pipes escaped."""
    return " ".join(str(text).split()).replace("|", "\\|")


def _code(x: Any) -> str:
    text = json.dumps(x, ensure_ascii=False)
    return "`" + text.replace("`", "'") + "`"


# ------------------------------------------------------------------ scenario (JSON Schema)


def _ref_name(ref: str) -> str:
    return ref.rsplit("/", 1)[-1]


def _type_of(prop: dict) -> str:
    if "$ref" in prop:
        name = _ref_name(prop["$ref"])
        return f"[{name}](#{name.lower()})"
    if "anyOf" in prop or "oneOf" in prop:
        kinds = [_type_of(p) for p in prop.get("anyOf", prop.get("oneOf", []))]
        return " or ".join(dict.fromkeys(kinds))
    if "const" in prop:
        return _code(prop["const"])
    if "enum" in prop:
        return "one of " + ", ".join(_code(v) for v in prop["enum"])
    kind = prop.get("type", "any")
    if kind == "array":
        if "prefixItems" in prop:
            return "[" + ", ".join(_type_of(p) for p in prop["prefixItems"]) + "]"
        return f"list of {_type_of(prop.get('items', {}))}"
    if kind == "string" and prop.get("format"):
        return f"string ({prop['format']})"
    return kind if isinstance(kind, str) else " or ".join(kind)


def _rules(prop: dict) -> list[str]:
    out = []
    for key, word in (
        ("minimum", "≥"),
        ("exclusiveMinimum", ">"),
        ("maximum", "≤"),
        ("exclusiveMaximum", "<"),
    ):
        if key in prop:
            out.append(
                f"{word} {prop[key]:g}"
                if isinstance(prop[key], (int, float))
                else f"{word} {prop[key]}"
            )
    for key, word in (("minItems", "at least {} items"), ("maxItems", "at most {} items"),
                      ("minLength", "at least {} characters"), ("maxLength", "at most {} characters")):  # fmt: skip
        if key in prop:
            out.append(word.format(prop[key]))
    if "pattern" in prop:
        out.append(f"matches `{prop['pattern']}`")
    for alt in prop.get("anyOf", []):
        out.extend(r for r in _rules(alt) if r not in out)
    if prop.get("type") == "array" and isinstance(prop.get("items"), dict):
        out.extend(f"each {r}" for r in _rules(prop["items"]))
    return out


def scenario_fields(schema: dict) -> dict[str, list[str]]:
    """Model name -> its fields, in the schema's order (what the page lists)."""
    models = {"Scenario": list(schema["properties"])}
    models.update(
        {
            name: list(d.get("properties", {}))
            for name, d in sorted(schema["$defs"].items())
            if "properties" in d
        }
    )
    return models


def scenario_page(schema: dict | None = None) -> str:
    from impulso.scenario.quantities import field_unit

    schema = schema or json.loads(
        (ROOT / "schema/scenario.schema.json").read_text(encoding="utf-8")
    )
    lines = [
        "# Scenario reference",
        "",
        "Generated from [the scenario's JSON Schema](https://json-schema.org/) in "
        "`schema/scenario.schema.json` (itself generated from the pydantic models), so it lists "
        "every field the validator takes. A field's unit is in its name (`mass_kg`, `altitude_km`; "
        "[conventions](../conventions.md)); the cross-field rules (thrust over mass, the step "
        "estimate, row limits) are in [the scenario guide](../scenario.md). Unknown keys are refused.",
        "",
    ]
    defs = {"Scenario": schema, **schema["$defs"]}
    for name, fields in scenario_fields(schema).items():
        model = defs[name]
        lines += [f"## {name}", ""]
        if model.get("description"):
            lines += [" ".join(model["description"].split()), ""]
        lines += ["| field | type | unit | default | rule |", "| --- | --- | --- | --- | --- |"]
        required = set(model.get("required", []))
        for field in fields:
            prop = model["properties"][field]
            default = (
                "required"
                if field in required
                else (_code(prop["default"]) if "default" in prop else "—")
            )
            rule = "; ".join(
                _rules(prop) + ([prop["description"]] if prop.get("description") else [])
            )
            lines.append(
                f"| `{field}` | {_cell(_type_of(prop))} | {_cell(field_unit(field) or '—')} | {_cell(default)} | {_cell(rule) or '—'} |"
            )
        lines.append("")
    return "\n".join(lines)


# ------------------------------------------------------------------ command line (typer)


def cli_page() -> str:
    import typer

    from impulso.cli import app

    # typer builds its command tree on its own copy of click's classes: read it by attribute.
    root = typer.main.get_command(app)
    lines = [
        "# Command-line reference",
        "",
        "Generated from the typer application (`impulso.cli:app`): every command, argument and "
        "option, with its default. Exit codes: 0 ok, 2 bad input (the message names the field "
        "and the rule), 1 anything else.",
        "",
        "Shell completion: `impulso --install-completion` installs it for the current shell "
        "(bash, zsh, fish, PowerShell); `impulso --show-completion` prints the script instead.",
        "",
    ]
    lines += _command_section("impulso", root, root)
    for name, cmd in root.commands.items():
        lines += _command_section(f"impulso {name}", cmd, root)
    return "\n".join(lines)


def _param_type(p, ctx) -> str:
    if getattr(p, "is_flag", False):
        return "flag"
    try:
        shown = p.display_type(ctx)
    except Exception:  # a typer internal changed: the name alone still documents it
        shown = ""
    return str(shown or "").strip() or "text"


def _command_section(title: str, cmd, root) -> list[str]:
    ctx = root.context_class(cmd, info_name=title)
    args = [p for p in cmd.params if p.param_type_name == "argument"]
    usage = " ".join([title, "[OPTIONS]", *(p.name.upper() for p in args)]) + (
        " COMMAND [ARGS]..." if cmd is root else ""
    )
    lines = [f"## `{title}`", "", (cmd.help or "").strip(), "", "```", usage, "```", ""]
    params = [p for p in cmd.params if not getattr(p, "hidden", False)]
    if params:
        lines += ["| argument or option | type | default | help |", "| --- | --- | --- | --- |"]
        for p in params:
            if p.param_type_name == "argument":
                names = f"`{p.name.upper()}`"
            else:
                names = ", ".join(f"`{o}`" for o in [*p.opts, *getattr(p, "secondary_opts", [])])
            default = None if callable(p.default) else p.default
            if p.required:
                shown = "required"
            elif default is None or (isinstance(default, (list, tuple)) and not default):
                shown = "—"
            else:
                shown = _code(default)
            lines.append(
                f"| {names} | {_cell(_param_type(p, ctx))} | {_cell(shown)} | {_cell(getattr(p, 'help', '') or '')} |"
            )
        lines.append("")
    return lines


# ------------------------------------------------------------------ HTTP API (OpenAPI)


def http_page(openapi: dict | None = None) -> str:
    openapi = openapi or json.loads((ROOT / "schema/openapi.json").read_text(encoding="utf-8"))
    info = openapi.get("info", {})
    lines = [
        "# HTTP API reference",
        "",
        f"Generated from `schema/openapi.json` ({info.get('title', '')} {info.get('version', '')}): "
        "the server's endpoints (`impulso serve`). A running server also serves its own "
        "interactive documentation at `/docs`, from files inside the package (no CDN). "
        "The [web app page](../web.md) explains the run lifecycle and the message codes.",
        "",
    ]
    for path, ops in openapi["paths"].items():
        for method, op in ops.items():
            lines += [f"## `{method.upper()} {path}`", "", f"**{op.get('summary', '')}**", ""]
            if op.get("description"):
                lines += [op["description"].strip(), ""]
            params = op.get("parameters", [])
            if params:
                lines += [
                    "| parameter | in | type | required | description |",
                    "| --- | --- | --- | --- | --- |",
                ]
                for p in params:
                    lines.append(
                        f"| `{p['name']}` | {p.get('in', '')} | {_cell(_type_of(p.get('schema', {})).replace('](#', '](#schema-'))} | "
                        f"{'yes' if p.get('required') else 'no'} | {_cell(p.get('description', ''))} |"
                    )
                lines.append("")
            body = op.get("requestBody", {}).get("content", {})
            for mime, content in body.items():
                lines += [f"Request body ({mime}): {_schema_name(content.get('schema', {}))}", ""]
            lines += ["| status | description | content |", "| --- | --- | --- |"]
            for status, resp in op.get("responses", {}).items():
                content = ", ".join(
                    f"{mime} {_schema_name(c.get('schema', {}))}".strip()
                    for mime, c in resp.get("content", {}).items()
                )
                lines.append(
                    f"| {status} | {_cell(resp.get('description', ''))} | {_cell(content) or '—'} |"
                )
            lines.append("")
    schemas = openapi.get("components", {}).get("schemas", {})
    if schemas:
        lines += [
            "## Schemas",
            "",
            "The bodies' models by name; the scenario itself is in [the scenario reference](scenario.md).",
            "",
        ]
        for name, s in schemas.items():
            fields = ", ".join(f"`{k}`" for k in s.get("properties", {}))
            lines += [
                f'<a id="schema-{name.lower()}"></a>**{name}**' + (f": {fields}" if fields else ""),
                "",
            ]
    return "\n".join(lines)


def _schema_name(schema: dict) -> str:
    if "$ref" in schema:
        name = _ref_name(schema["$ref"])
        return f"[{name}](#schema-{name.lower()})"
    if schema.get("type") == "array" and "$ref" in schema.get("items", {}):
        return f"list of {_schema_name(schema['items'])}"
    return schema.get("type", "")


# ------------------------------------------------------------------ presets, benchmarks


def preset_page(name: str) -> str:
    from impulso import presets

    layout = ROOT / "docs" / "layouts" / f"{name}.md"
    lines = [
        f"# Preset `{name}`",
        "",
        f"**{presets.title(name)}.** {presets.description(name)}",
        "",
        f"`impulso new --preset {name} > {name}.yaml` prints this file; in Python, "
        f'`impulso.presets.get("{name}")`; in the web app, the preset menu.'
        + (
            f" What its thrusters can do: [its layout page](../layouts/{name}.md)."
            if layout.exists()
            else ""
        ),
        "",
        "```yaml",
        presets.text(name).rstrip(),
        "```",
        "",
    ]
    return "\n".join(lines)


def preset_names() -> list[str]:
    from impulso import presets

    return presets.names()


def benchmarks_page() -> str:
    return (ROOT / "benches" / "README.md").read_text(encoding="utf-8")
