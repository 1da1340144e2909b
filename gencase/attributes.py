"""GenCase's rules for the attributes of ``<commands>`` and ``<casedef>`` elements: those it
reads without a default (a missing one stops the case), and those it does not read (ignored,
with a warning naming the file and line)."""

from __future__ import annotations

from sphsolver.errors import InputError, closest_name

COMMON_ATTRS = {"comment", "units_comment", "if"}
# GenCase reads x, y and z of these without a default ("Attribute 'z' is missing"); of
# <drawscale> and <drawmove> it does not require them
XYZ_REQUIRED = {"point", "size", "endpoint", "move", "scale", "extrude", "setlinebegin",
                "drawpoint"}
XYZ_TAGS = {"point", "size", "endpoint", "move", "scale", "extrude", "drawscale", "drawmove",
            "direction", "setlinebegin", "drawlineto", "drawpoint"}


def warn_unused_attributes(file, node, allowed, warn):
    """GenCase ignores the attributes it does not read (``name`` on <setmkfluid>, ``cmt`` on
    <drawbox>, ``mask`` on <drawsphere>): each one is named in a warning, nothing more.
    '_name' and 'name0' (a disabled copy of an attribute) are GenCase's ways of switching an
    attribute off: silently ignored."""
    for k in node.attrib:
        if k.startswith("_") or k in allowed or k.rstrip("0123456789") in allowed:
            continue
        warn(f"{file}:{node.line}: attribute '{k}' of <{node.tag}> is not used (GenCase "
             f"ignores it; {closest_name(k, allowed)})")


def missing_attribute(file, node, key):
    """The error for an attribute GenCase requires; names a misspelt copy of it if given."""
    near = [k for k in node.attrib if closest_name(k, [key]).startswith("did you mean")]
    given = f" (the attribute '{near[0]}' given is not '{key}')" if near else ""
    return InputError(f"<{node.tag}> needs the attribute '{key}'{given}", file=file,
                      line=node.line, valid=f'write <{node.tag} {key}="..." />')
