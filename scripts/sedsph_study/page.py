"""A report page as a list of blocks, written as Markdown and as HTML from the same blocks.

Blocks: heading, paragraph (text with `code` spans), table (header, rows, optional caption), image (file
beside the page, caption), links (text, href) and code (a preformatted block). No markup library: the
HTML is escaped text in a fixed skeleton with a little CSS.
"""
import html
import re

CODE_SPAN = re.compile(r"`([^`]+)`")
CSS = """body{font-family:sans-serif;max-width:68em;margin:2em auto;padding:0 1em;line-height:1.4;color:#222}
table{border-collapse:collapse;margin:.6em 0}th,td{border:1px solid #bbb;padding:.2em .6em}
td.n{text-align:right;font-variant-numeric:tabular-nums}caption{caption-side:top;text-align:left;
font-size:.9em;padding:.3em 0}img{max-width:100%;border:1px solid #ddd}figure{margin:1em 0}
figcaption{font-size:.9em;color:#444}pre{background:#f4f4f4;padding:.6em;overflow-x:auto}
code{background:#f4f4f4;padding:0 .2em}"""
NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


class Page:
    def __init__(self, title):
        self.title = title
        self.blocks = [("heading", 1, title)]

    def heading(self, level, text):
        self.blocks.append(("heading", level, text))

    def para(self, text):
        self.blocks.append(("para", text))

    def table(self, header, rows, caption=""):
        self.blocks.append(("table", header, rows, caption))

    def image(self, src, caption):
        self.blocks.append(("image", src, caption))

    def links(self, items):
        self.blocks.append(("links", items))

    def code(self, text):
        self.blocks.append(("code", text))


def numeric(rows, column):
    """A column of numbers (ignoring empty and '-' cells), right-aligned; the first column never is."""
    cells = [str(r[column]) for r in rows if column < len(r) and str(r[column]) not in ("", "-")]
    return column > 0 and bool(cells) and all(NUMBER.match(c) for c in cells)


def _md_cell(text):
    return str(text).replace("|", "\\|")


def markdown(page):
    out = []
    for b in page.blocks:
        kind = b[0]
        if kind == "heading":
            out.append("#" * b[1] + " " + b[2])
        elif kind == "para":
            out.append(b[1])
        elif kind == "table":
            _, header, rows, caption = b
            lines = (["Table: " + caption, ""] if caption else []) + [
                "| " + " | ".join(_md_cell(h) for h in header) + " |",
                "|" + "|".join("---:" if numeric(rows, k) else ":---" for k in range(len(header))) + "|"]
            lines += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in rows]
            out.append("\n".join(lines))
        elif kind == "image":
            out.append("![%s](%s)\n\n*%s*" % (b[2], b[1], b[2]))
        elif kind == "links":
            out.append("\n".join("- [%s](%s)" % (text, href) for text, href in b[1]))
        elif kind == "code":
            out.append("```\n" + b[1] + "\n```")
    return "\n\n".join(out) + "\n"


def _inline(text):
    return CODE_SPAN.sub(r"<code>\1</code>", html.escape(text, quote=False))


def _td(cell, right):
    return ('<td class="n">%s</td>' if right else "<td>%s</td>") % html.escape(str(cell), quote=False)


def html_page(page):
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           "<title>%s</title>" % html.escape(page.title), "<style>%s</style>" % CSS, "</head>", "<body>"]
    for b in page.blocks:
        kind = b[0]
        if kind == "heading":
            out.append("<h%d>%s</h%d>" % (b[1], _inline(b[2]), b[1]))
        elif kind == "para":
            out.append("<p>%s</p>" % _inline(b[1]))
        elif kind == "table":
            _, header, rows, caption = b
            out.append("<table>" + ("<caption>%s</caption>" % _inline(caption) if caption else ""))
            out.append("<tr>%s</tr>" % "".join("<th>%s</th>" % html.escape(str(h)) for h in header))
            right = [numeric(rows, k) for k in range(len(header))]
            out += ["<tr>%s</tr>" % "".join(_td(c, right[k]) for k, c in enumerate(r)) for r in rows]
            out.append("</table>")
        elif kind == "image":
            out.append('<figure><img src="%s" alt="%s"><figcaption>%s</figcaption></figure>'
                       % (html.escape(b[1]), html.escape(b[2]), _inline(b[2])))
        elif kind == "links":
            out.append("<ul>%s</ul>" % "".join('<li><a href="%s">%s</a></li>' % (html.escape(h), _inline(t))
                                                for t, h in b[1]))
        elif kind == "code":
            out.append("<pre>%s</pre>" % html.escape(b[1]))
    out += ["</body>", "</html>"]
    return "\n".join(out) + "\n"
