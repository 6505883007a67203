"""XML parsed into elements that remember their line, for the importers' error messages
(ElementTree's C parser does not keep lines).  The importers (urdf.py, mjcf.py) are the only
modules that read XML, through this one."""
import xml.parsers.expat


class Element:
    __slots__ = ("tag", "attrib", "children", "line", "path")

    def __init__(self, tag, attrib, line, path):
        self.tag, self.attrib, self.children, self.line, self.path = tag, attrib, [], line, path

    def find(self, tag):
        for child in self.children:
            if child.tag == tag:
                return child
        return None

    def findall(self, tag):
        return [c for c in self.children if c.tag == tag]


def parse_xml(text, path, error):
    """The root Element of ``text``; malformed XML raises ``error(path, line, "XML", message)``."""
    parser = xml.parsers.expat.ParserCreate()
    stack, root = [], []

    def start(tag, attrib):
        element = Element(tag, attrib, parser.CurrentLineNumber, path)
        (stack[-1].children if stack else root).append(element)
        stack.append(element)

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda tag: stack.pop()
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        raise error(path, exc.lineno, "XML", f"malformed XML: {exc}") from None
    return root[0]
