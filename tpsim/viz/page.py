"""A static HTML page (no server, no external files but the figures) with a sortable case table."""

from __future__ import annotations

import html
import math
from collections.abc import Sequence
from typing import Any

# Sorting by a header click: numeric where every cell of the column has data-v, else text.
_SCRIPT = """
document.querySelectorAll('table.cases th').forEach(function (th, col) {
  th.addEventListener('click', function () {
    var body = th.closest('table').tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    var asc = th.getAttribute('data-order') !== 'asc';
    th.closest('tr').querySelectorAll('th').forEach(function (h) {
      h.removeAttribute('data-order'); });
    th.setAttribute('data-order', asc ? 'asc' : 'desc');
    function val(r) { var c = r.cells[col]; var v = c.getAttribute('data-v');
      return v === null ? c.textContent : (v === '' ? NaN : parseFloat(v)); }
    rows.sort(function (a, b) {
      var x = val(a), y = val(b), r;
      if (typeof x === 'number' && typeof y === 'number') {
        if (isNaN(x) || isNaN(y)) { return isNaN(x) - isNaN(y); }
        r = x - y;
      } else { r = String(x).localeCompare(String(y)); }
      return asc ? r : -r;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
"""
_STYLE = """
body { font-family: sans-serif; margin: 1.5em; }
table.cases { border-collapse: collapse; font-size: 13px; }
table.cases th, table.cases td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
table.cases th { background: #eee; cursor: pointer; user-select: none; }
table.cases th[data-order=asc]::after { content: ' \\25B2'; }
table.cases th[data-order=desc]::after { content: ' \\25BC'; }
.figs { display: flex; flex-wrap: wrap; gap: 12px; }
.figs figure { margin: 0; } .figs img { width: 420px; }
"""


def format_value(v: Any, digits: int = 3) -> str:
    """A table cell: floats with ``digits`` decimals, NaN / None as empty."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def cases_page(
    title: str,
    notes: Sequence[str],
    columns: Sequence[str],
    rows: Sequence[dict[str, Any]],
    figures: Sequence[str | None],
) -> str:
    """The page's HTML: ``notes`` as paragraphs, the table of ``rows`` (one per case, columns in
    order, a ``#`` column linking to the case's figure) and the ``figures`` (relative paths, one
    per row or None) inline below it."""
    esc = html.escape
    head = "".join(f"<th>{esc(c)}</th>" for c in ["#", *columns])
    body = []
    for i, (r, fig) in enumerate(zip(rows, figures, strict=True), start=1):
        link = f'<a href="#case-{i}">{i}</a>' if fig else str(i)
        cells = [f'<td data-v="{i}">{link}</td>']
        for c in columns:
            v = r.get(c)
            num = isinstance(v, int | float) and not isinstance(v, bool)
            attr = f' data-v="{format_value(v, 6)}"' if num else ""
            cells.append(f"<td{attr}>{esc(format_value(v))}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    figs = [
        f'<figure id="case-{i}"><img src="{esc(f)}" alt="case {i}"><figcaption>case {i}: '
        f"{esc(rows[i - 1]['file'])} frame {rows[i - 1]['frame']} agent "
        f"{rows[i - 1]['agent']}</figcaption></figure>"
        for i, f in enumerate(figures, start=1)
        if f
    ]
    return "\n".join(
        [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            f"<title>{esc(title)}</title>",
            f"<style>{_STYLE}</style></head><body>",
            f"<h1>{esc(title)}</h1>",
            *[f"<p>{esc(n)}</p>" for n in notes],
            '<table class="cases"><thead><tr>' + head + "</tr></thead><tbody>",
            *body,
            "</tbody></table>",
            '<h2>Figures</h2><div class="figs">',
            *figs,
            "</div>",
            f"<script>{_SCRIPT}</script>",
            "</body></html>",
            "",
        ]
    )
