"""Rendering of the Jinja2 templates in `templates/`.

Every generated file starts with a comment naming its template; templates
write that line themselves with `{{ generated_from }}` so the comment syntax
fits the file type.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import jinja2

from catkinpy.resources import templates_dir


@cache
def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )


def render(template: str, **context: Any) -> str:
    """Render `templates/<template>` with `context`."""
    env = _environment()
    return env.get_template(template).render(
        generated_from=f"generated from catkinpy/templates/{template}", **context
    )


def template_names(prefix: str = "") -> list[str]:
    return sorted(n for n in _environment().list_templates() if n.startswith(prefix))
