"""BVH files: data model, writer, tolerant reader, strict validator and forward kinematics.

One format, one module per job (see ``reference/bvh-interop.md`` and DESIGN §3); this package
only gathers their public names:

- :mod:`~actorsh.bvh.document`: :class:`BvhJoint`, :class:`BvhDocument` (motion ``(F, C)``),
  :func:`document_from_arrays` and the channel names.
- :mod:`~actorsh.bvh.write`: :func:`format_bvh` / :func:`write_bvh` write the exact byte layout
  that Blender, three.js and bvhacker all read (tabs, braces on their own lines, LF, no BOM,
  ``%.6f`` numbers, ``Frame Time`` with 7 decimals); write → read → write gives the same bytes.
- :mod:`~actorsh.bvh.read`: :func:`parse_bvh` / :func:`read_bvh` read real-world files (CRLF or
  CR, BOM, any channel layout and rotation order per joint, ``{`` on the header line,
  exponents). Damage raises :class:`~actorsh.errors.DataError` naming the file and line.
- :mod:`~actorsh.bvh.validate` (with :mod:`~actorsh.bvh.validate_hierarchy`,
  :mod:`~actorsh.bvh.validate_motion` and :mod:`~actorsh.bvh.issues`):
  :func:`validate_bvh_text` lists every way a text departs from what actorsh writes, as
  :class:`Issue` objects with line numbers: the writer checklist and the importer pitfall table
  of ``bvh-interop.md`` are errors, the softer checks are warnings.
- :mod:`~actorsh.bvh.kinematics`: :func:`forward_kinematics_doc` and :func:`end_site_positions`.
- :mod:`~actorsh.bvh.syntax`: the lexical rules (tokens, numbers, names) the others share.

Position channels on joints other than the root (e.g. the Bandai Namco dataset) are read
the way Blender reads them: the channel values *replace* the joint's OFFSET as its
translation from the parent. (three.js instead adds them to the OFFSET, which is why the
validator rejects such files for output.)
"""

from __future__ import annotations

from actorsh.bvh.document import (
    CHANNEL_NAMES,
    DEFAULT_ROTATION_ORDER,
    POSITION_CHANNELS,
    ROTATION_CHANNELS,
    ROTATION_ORDERS,
    BvhDocument,
    BvhJoint,
    document_from_arrays,
    root_channels,
    rotation_channels,
)
from actorsh.bvh.issues import MAX_ISSUES_PER_CODE, Issue, Severity, has_errors
from actorsh.bvh.kinematics import end_site_positions, forward_kinematics_doc
from actorsh.bvh.read import parse_bvh, read_bvh
from actorsh.bvh.syntax import NAME_PATTERN
from actorsh.bvh.validate import validate_bvh_file, validate_bvh_text
from actorsh.bvh.write import BvhWriteError, convention_problems, format_bvh, write_bvh

__all__ = [
    # document
    "POSITION_CHANNELS",
    "ROTATION_CHANNELS",
    "CHANNEL_NAMES",
    "ROTATION_ORDERS",
    "DEFAULT_ROTATION_ORDER",
    "BvhJoint",
    "BvhDocument",
    "document_from_arrays",
    "rotation_channels",
    "root_channels",
    # syntax
    "NAME_PATTERN",
    # write
    "BvhWriteError",
    "convention_problems",
    "format_bvh",
    "write_bvh",
    # read
    "parse_bvh",
    "read_bvh",
    # validate
    "Severity",
    "Issue",
    "MAX_ISSUES_PER_CODE",
    "has_errors",
    "validate_bvh_text",
    "validate_bvh_file",
    # kinematics
    "forward_kinematics_doc",
    "end_site_positions",
]
