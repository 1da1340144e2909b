"""A lenient XML reader for DualSPHysics case files (GenCase's dialect).

GenCase accepts files a strict XML parser rejects, and real cases depend on it: ``<`` and
``>`` inside attribute values, ``--`` inside comments, attributes with no blank between
them.  This reader accepts those, keeps the source line of every element and reports what
is really broken (an unclosed element, a mismatched closing tag, text after the root) as
:class:`sphsolver.errors.InputError` naming the file and line.

The result is a tree of :class:`sphsolver.io.XmlNode`.  Elements whose name starts with
``_`` (the examples' way of switching a command off) are dropped with their content.
"""

from __future__ import annotations

import bisect
import re

from sphsolver.errors import InputError
from sphsolver.io import XmlNode

_NAME = r"[A-Za-z_:][-A-Za-z0-9_:.]*"
_NAME_RE = re.compile(_NAME)
_ATTR_RE = re.compile(r"\s*(" + _NAME + r")\s*=\s*(\"[^\"]*\"|'[^']*')")
_ENTITY_RE = re.compile(r"&(#x[0-9a-fA-F]+|#[0-9]+|[A-Za-z]+);")
_ENTITIES = {"lt": "<", "gt": ">", "amp": "&", "quot": '"', "apos": "'"}


def unescape(text: str) -> str:
    def rep(m):
        e = m.group(1)
        if e.startswith("#x"):
            return chr(int(e[2:], 16))
        if e.startswith("#"):
            return chr(int(e[1:]))
        return _ENTITIES.get(e, m.group(0))
    return _ENTITY_RE.sub(rep, text) if "&" in text else text


def escape_attr(text: str) -> str:
    return (str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;"))


def escape_text(text: str) -> str:
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


class _Lines:
    def __init__(self, text):
        self.nl = [m.start() for m in re.finditer("\n", text)]

    def __call__(self, pos):
        return bisect.bisect_left(self.nl, pos) + 1


def parse_file(path: str, drop_underscore: bool = True) -> XmlNode:
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as exc:
        raise InputError(f"cannot read the case file ({exc.strerror})", file=path,
                         valid="give the path of an existing DualSPHysics XML case") from None
    for enc in ("utf-8", "latin-1"):
        try:
            text = data.decode(enc)
            break
        except UnicodeDecodeError:
            continue
    if text.startswith("\ufeff"):
        text = text[1:]
    return parse_string(text, path, drop_underscore)


def parse_string(text: str, file: str = "<string>", drop_underscore: bool = True) -> XmlNode:
    """The element tree of ``text`` (``file``: the name errors give)."""
    return _Parser(text, file, drop_underscore).parse()


class _Parser:
    """One pass over ``text``: ``stack`` holds the open elements, ``dropped_depth`` is > 0
    while inside an element whose name starts with '_' (dropped with its content)."""

    def __init__(self, text, file, drop_underscore):
        self.text, self.file, self.drop_underscore = text, file, drop_underscore
        self.line_of = _Lines(text)
        self.root = None
        self.stack = []
        self.dropped_depth = 0

    def err(self, what, at, valid=None):
        raise InputError(f"malformed XML: {what}", file=self.file, line=self.line_of(at),
                         valid=valid or "GenCase XML needs matching <tag>...</tag> or <tag/>")

    def parse(self) -> XmlNode:
        text, n, pos = self.text, len(self.text), 0
        while pos < n:
            lt = text.find("<", pos)
            if lt < 0:
                self._text(pos, n, "text after the root element")
                break
            if lt > pos:
                self._text(pos, lt, "text outside the root element")
            pos = self._markup(lt)
        if self.stack:
            top = self.stack[-1]
            raise InputError(f"malformed XML: element <{top.tag}> opened at line {top.line} "
                             f"is never closed (the document ends first)", file=self.file,
                             line=top.line, valid=f"add </{top.tag}>")
        if self.root is None:
            raise InputError("malformed XML: no root element", file=self.file,
                             valid="a DualSPHysics case starts with <case>")
        _strip(self.root)
        return self.root

    def _text(self, start, end, outside):
        """Character data text[start:end]: the open element's text; an error ``outside``
        when it is not blank and no element is open."""
        chunk = self.text[start:end]
        if self.stack:
            if not self.dropped_depth:
                self.stack[-1].text += unescape(chunk)
        elif chunk.strip():
            self.err(outside, start)

    def _markup(self, lt) -> int:
        """The markup starting at ``lt`` (a '<'); returns the position after it."""
        text = self.text
        if text.startswith("<!--", lt):
            end = text.find("-->", lt + 4)
            if end < 0:
                self.err("comment not closed (missing -->)", lt)
            return end + 3
        if text.startswith("<![CDATA[", lt):
            end = text.find("]]>", lt)
            if end < 0:
                self.err("CDATA section not closed", lt)
            if self.stack and not self.dropped_depth:
                self.stack[-1].text += text[lt + 9:end]
            return end + 3
        if text.startswith("<?", lt):
            end = text.find("?>", lt)
            if end < 0:
                self.err("processing instruction not closed (missing ?>)", lt)
            return end + 2
        if text.startswith("<!", lt):
            end = text.find(">", lt)
            if end < 0:
                self.err("declaration not closed", lt)
            return end + 1
        if text.startswith("</", lt):
            return self._closing_tag(lt)
        return self._opening_tag(lt)

    def _closing_tag(self, lt) -> int:
        text = self.text
        m = _NAME_RE.match(text, lt + 2)
        end = text.find(">", lt)
        if not m or end < 0 or text[m.end():end].strip():
            self.err("bad closing tag", lt)
        name = m.group(0)
        if not self.stack:
            self.err(f"closing tag </{name}> without an opening tag", lt)
        top = self.stack[-1]
        if top.tag != name:
            self.err(f"closing tag </{name}> does not match <{top.tag}> opened at line "
                     f"{top.line}", lt, f"close <{top.tag}> first")
        self.stack.pop()
        if self.dropped_depth:
            self.dropped_depth -= 1
        return end + 1

    def _opening_tag(self, lt) -> int:
        m = _NAME_RE.match(self.text, lt + 1)
        if not m:
            self.err("'<' not followed by an element name", lt,
                     "write &lt; for a literal '<' in text")
        name = m.group(0)
        attrib, selfclose, i = self._attributes(name, lt, m.end())
        node = XmlNode(tag=name, attrib=attrib, line=self.line_of(lt))
        parent = self.stack[-1] if self.stack else None
        hidden = self.dropped_depth > 0 or (self.drop_underscore and name.startswith("_"))
        if parent is None:
            if self.root is not None:
                self.err(f"a second root element <{name}>", lt)
            self.root = node
        elif not hidden:
            parent.children.append(node)
        if not selfclose:
            self.stack.append(node)
            if hidden:
                self.dropped_depth += 1
        return i

    def _attributes(self, name, lt, i):
        """(attributes, self-closing, position after the tag) of the tag <name at ``lt``
        whose attributes start at ``i``; quoted values may hold < and >."""
        text, n = self.text, len(self.text)
        attrib = {}
        while True:
            am = _ATTR_RE.match(text, i)
            if am:
                attrib[am.group(1)] = unescape(am.group(2)[1:-1])
                i = am.end()
                continue
            j = i
            while j < n and text[j] in " \t\r\n":
                j += 1
            if j >= n:
                self.err(f"element <{name}> not closed (end of file inside the tag)", lt)
            if text[j] == ">":
                return attrib, False, j + 1
            if text.startswith("/>", j):
                return attrib, True, j + 2
            # an attribute without a value or quotes: report it
            bad = re.match(r"[^\s>/]+", text[j:])
            self.err(f"bad attribute '{bad.group(0) if bad else text[j]}' in <{name}>", j,
                     'attributes are written name="value"')


def _strip(node):
    node.text = node.text.strip()
    for c in node.children:
        _strip(c)


def to_string(node: XmlNode, indent: int = 0) -> str:
    """The tree as XML text (for the resolved OUTDIR/NAME.xml)."""
    pad = "    " * indent
    attrs = "".join(f' {k}="{escape_attr(v)}"' for k, v in node.attrib.items())
    if not node.children and not node.text:
        return f"{pad}<{node.tag}{attrs} />\n"
    if not node.children:
        return f"{pad}<{node.tag}{attrs}>{escape_text(node.text)}</{node.tag}>\n"
    out = [f"{pad}<{node.tag}{attrs}>"]
    if node.text:
        out.append(escape_text(node.text))
    out.append("\n")
    for c in node.children:
        out.append(to_string(c, indent + 1))
    out.append(f"{pad}</{node.tag}>\n")
    return "".join(out)
