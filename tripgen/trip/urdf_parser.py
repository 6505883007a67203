"""TriP's ``trip_kinematics.urdf_parser``: ``from_urdf`` and ``align_vectors``.

``from_urdf`` is tripgen's importer: frames are named after links (TriP names them after joints
with derived suffixes), an omitted ``<axis>`` is URDF's default +x (TriP assumes +z), limits and
mimic joints are kept.  A file that is not XML raises an error that is also
``xml.etree.ElementTree.ParseError``; one that is not a valid URDF robot a ``ValueError``.
"""
from ..frames import align_vectors
from ..readers.urdf import from_urdf

__all__ = ["align_vectors", "from_urdf"]
